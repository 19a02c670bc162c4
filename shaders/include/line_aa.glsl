// Coverage of a pixel by a stroke of half width `half_width` at distance `dist` (pixels)
// from its centre line: a one-pixel linear ramp at the edge, so strokes antialias without MSAA.
float stroke_coverage(float dist, float half_width) {
    return clamp(half_width + 0.5 - dist, 0.0, 1.0);
}

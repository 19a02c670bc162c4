// Coverage of a line quad's fragment (lines.geom's quad coordinates): round caps,
// antialiased edges, dashed when u_dash > 0 (dash and gap of u_dash pixels, phase restarting
// on each edge), all or nothing when u_hard.
#include "line_aa.glsl"
uniform float u_width;
uniform float u_dash;
uniform bool u_hard;  // aliased: full coverage or nothing (stencil outlines mark whole pixels)

float line_coverage(vec2 coord, float len) {
    float along = max(max(-coord.x, coord.x - len), 0.0);
    float dist = length(vec2(along, coord.y));
    float coverage = stroke_coverage(dist, 0.5 * u_width);
    if (u_dash > 0.0) {
        float phase = mod(clamp(coord.x, 0.0, len), 2.0 * u_dash);
        coverage *= clamp(0.5 * u_dash - min(phase, 2.0 * u_dash - phase) + 0.5, 0.0, 1.0);
    }
    if (u_hard) coverage = coverage >= 0.5 ? 1.0 : 0.0;
    return coverage;
}

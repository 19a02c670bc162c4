// Hatch bands: band k of u_bands (0 = darkest) covers max(n.l, 0) in [k, k + 1) / u_bands, as the
// toon ramp divides it. u_band[k] = (spacing in target pixels, 0 = blank; cos angle; sin angle;
// 1 if crossed by a second direction at angle + 90 degrees).
#include "line_aa.glsl"
uniform vec4 u_band[8];
uniform int u_bands;
uniform float u_ink_width;  // target pixels
uniform vec4 u_ink;
uniform vec4 u_paper;  // between the lines: the clear color (premultiplied)

int hatch_band(float s) {
    return clamp(int(s * float(u_bands)), 0, u_bands - 1);
}

// Coverage of lines at the integers of g, which changes by `rate` per pixel across them.
float hatch_lines(float g, float rate) {
    float d = abs(fract(g + 0.5) - 0.5) / max(rate, 1e-6);  // pixels to the nearest line
    return stroke_coverage(d, 0.5 * u_ink_width);
}

// Ink over paper; coverage k in [0, 1], premultiplied like the blended clear.
vec4 hatch_paint(float k) {
    float a = k * u_ink.a;
    return u_paper * (1.0 - a) + vec4(u_ink.rgb, 1.0) * a;
}

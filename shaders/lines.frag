#version 330 core
// Antialiased stroke with round caps, from the quad coordinates of lines.geom;
// dashed when u_dash > 0 (dash and gap of u_dash pixels, phase restarting on each edge).
#include "line_aa.glsl"
uniform vec4 u_color;
uniform float u_width;
uniform float u_dash;
uniform bool u_hard;  // aliased: full coverage or nothing (stencil outlines mark whole pixels)
in vec2 v_coord;
flat in float v_length;
out vec4 out_color;

void main() {
    float along = max(max(-v_coord.x, v_coord.x - v_length), 0.0);
    float dist = length(vec2(along, v_coord.y));
    float coverage = stroke_coverage(dist, 0.5 * u_width);
    if (u_dash > 0.0) {
        float phase = mod(clamp(v_coord.x, 0.0, v_length), 2.0 * u_dash);
        coverage *= clamp(0.5 * u_dash - min(phase, 2.0 * u_dash - phase) + 0.5, 0.0, 1.0);
    }
    if (u_hard) coverage = coverage >= 0.5 ? 1.0 : 0.0;
    if (coverage <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * coverage);
}

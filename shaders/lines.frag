#version 330 core
// Antialiased stroke with round caps, from the quad coordinates of lines.geom;
// dashed when u_dash > 0 (see line_stroke.glsl).
#include "line_stroke.glsl"
uniform vec4 u_color;
in vec2 v_coord;
flat in float v_length;
out vec4 out_color;

void main() {
    float coverage = line_coverage(v_coord, v_length);
    if (coverage <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * coverage);
}

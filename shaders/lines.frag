#version 330 core
// Antialiased stroke with round caps, from the quad coordinates of lines.geom.
#include "line_aa.glsl"
uniform vec4 u_color;
uniform float u_width;
in vec2 v_coord;
flat in float v_length;
out vec4 out_color;

void main() {
    float along = max(max(-v_coord.x, v_coord.x - v_length), 0.0);
    float dist = length(vec2(along, v_coord.y));
    float coverage = stroke_coverage(dist, 0.5 * u_width);
    if (coverage <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * coverage);
}

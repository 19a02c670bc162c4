#version 330 core
// Gooch cool-to-warm: mix(cool, warm, (1 + n.l) / 2) with cool/warm already tinted by the color.
#include "lighting.glsl"
#include "wire_texture.glsl"
uniform vec3 u_cool;
uniform vec3 u_warm;
uniform float u_alpha;
uniform vec3 u_light;
in vec3 v_normal;
in vec3 v_view_pos;
out vec4 out_color;

void main() {
    float k = 0.5 * (1.0 + dot(facing_normal(v_normal), u_light));
    out_color = apply_wire(vec4(mix(u_cool, u_warm, k), u_alpha));
}

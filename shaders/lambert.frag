#version 330 core
// color * max(n.l, 0) + color * ambient.
#include "lighting.glsl"
#include "wire_texture.glsl"
uniform vec4 u_color;
uniform vec3 u_light;
uniform float u_ambient;
in vec3 v_normal;
in vec3 v_view_pos;
out vec4 out_color;

void main() {
    float d = diffuse(facing_normal(v_normal), u_light);
    out_color = apply_wire(vec4(u_color.rgb * min(d + u_ambient, 1.0), u_color.a));
}

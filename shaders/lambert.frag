#version 330 core
// color * max(n.l, 0) + color * ambient.
#include "lighting.glsl"
#include "asset.glsl"
#include "wire_texture.glsl"
#include "silhouette_ink.glsl"
#include "gbuffer.glsl"
uniform vec4 u_color;
uniform vec3 u_light;
uniform float u_ambient;
in vec3 v_normal;
in vec3 v_view_pos;
layout(location = 0) out vec4 out_color;

void main() {
    write_gbuffer(v_view_pos);
    vec4 color = surface_color(u_color);
    float d = surface_unlit() ? 1.0 : min(diffuse(facing_normal(v_normal), u_light) + u_ambient, 1.0);
    out_color = apply_silhouette(apply_wire(vec4(color.rgb * d, color.a)));
}

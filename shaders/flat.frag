#version 330 core
// The base color (or the asset's), unlit.
#include "lighting.glsl"
#include "asset.glsl"
#include "wire_texture.glsl"
#include "silhouette_ink.glsl"
#include "gbuffer.glsl"
uniform vec4 u_color;
in vec3 v_normal;
in vec3 v_view_pos;
layout(location = 0) out vec4 out_color;

void main() {
    write_gbuffer(v_view_pos);
    out_color = apply_silhouette(apply_wire(surface_color(u_color)));
}

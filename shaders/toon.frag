#version 330 core
// Diffuse in few tones through a 1D ramp; optional one-tone specular through a second ramp.
#include "lighting.glsl"
#include "ramp.glsl"
#include "asset.glsl"
#include "wire_texture.glsl"
#include "silhouette_ink.glsl"
#include "gbuffer.glsl"
uniform sampler2D u_tones;
uniform sampler2D u_specular_ramp;
uniform vec4 u_specular_color;
uniform bool u_specular;
uniform bool u_orthographic;
uniform vec3 u_light;
in vec3 v_normal;
in vec3 v_view_pos;
layout(location = 0) out vec4 out_color;

void main() {
    write_gbuffer(v_view_pos);
    vec3 n = facing_normal(v_normal);
    vec4 color = tone(u_tones, n, u_light);
#ifdef ASSET_COLOR
    // the ramp holds a brightness profile: tone k is the asset color x b_k
    vec4 asset = surface_color(vec4(1.0));
    color = surface_unlit() ? asset : vec4(asset.rgb * color.rgb, 1.0);
#endif
    if (u_specular) {
        vec3 h = normalize(u_light + view_vector(v_view_pos, u_orthographic));
        color.rgb = mix(color.rgb, u_specular_color.rgb, highlight(u_specular_ramp, n, h));
    }
    out_color = apply_silhouette(apply_wire(color));
}

#version 330 core
// Gooch cool-to-warm: mix(cool, warm, (1 + n.l) / 2) with cool/warm already tinted by the color.
#include "lighting.glsl"
#include "asset.glsl"
#include "wire_texture.glsl"
#include "silhouette_ink.glsl"
#include "gbuffer.glsl"
uniform vec3 u_cool;
uniform vec3 u_warm;
uniform float u_alpha;
uniform vec3 u_light;
in vec3 v_normal;
in vec3 v_view_pos;
layout(location = 0) out vec4 out_color;

#ifdef ASSET_COLOR
// cool/warm tinted per fragment by the asset color: cool + alpha * color, warm + beta * color
uniform vec3 u_cool_base;
uniform vec3 u_warm_base;
uniform vec2 u_tint;  // (alpha, beta)
#endif

void main() {
    write_gbuffer(v_view_pos);
    float k = 0.5 * (1.0 + dot(facing_normal(v_normal), u_light));
#ifdef ASSET_COLOR
    vec3 c = surface_color(vec4(1.0)).rgb;
    vec3 cool = clamp(u_cool_base + u_tint.x * c, 0.0, 1.0);
    vec3 warm = clamp(u_warm_base + u_tint.y * c, 0.0, 1.0);
    out_color = apply_silhouette(apply_wire(surface_unlit() ? vec4(c, 1.0) : vec4(mix(cool, warm, k), 1.0)));
#else
    out_color = apply_silhouette(apply_wire(vec4(mix(u_cool, u_warm, k), u_alpha)));
#endif
}

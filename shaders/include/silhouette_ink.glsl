// Sphere-map silhouette ink (silhouette.method = texture, renderer/raster/passes/
// silhouette_texture.py): the ring texture sampled at the sphere-map coordinate of the
// smooth view-space normal; the hardware's mip level keeps the ring its width in pixels.
// Needs lighting.glsl (view_vector) included before it.
#include "sphere_map.glsl"

float sphere_ink(sampler2D ring, vec3 normal, vec3 view_pos, bool orthographic) {
    vec3 v = view_vector(view_pos, orthographic);
    return texture(ring, sphere_map_coord(normalize(normal), v)).r;
}

// The fill with the ink folded in (compiled with SILHOUETTE_TEXTURE): the same "over" the
// separate pass blends with (rgb mixed by the ink's alpha, alpha accumulated), computed in
// the fill's fragment, so the surface is drawn once. The interpolants are the separate
// pass's: smooth normal and position at the centroid of the covered samples.
#ifdef SILHOUETTE_TEXTURE
uniform sampler2D u_sil_ring;
uniform vec4 u_sil_color;
uniform bool u_sil_orthographic;
centroid in vec3 v_sil_normal;
centroid in vec3 v_sil_view_pos;

vec4 apply_silhouette(vec4 color) {
    float a = u_sil_color.a * sphere_ink(u_sil_ring, v_sil_normal, v_sil_view_pos, u_sil_orthographic);
    return vec4(mix(color.rgb, u_sil_color.rgb, a), a + color.a * (1.0 - a));
}
#else
vec4 apply_silhouette(vec4 color) {
    return color;
}
#endif

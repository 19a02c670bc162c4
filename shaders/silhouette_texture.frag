#version 330 core
// Sphere-map silhouette: ink from a mipmapped ring texture indexed by the view-space normal
// (dark where n.v -> 0), blended over the fill. The mip level, chosen from the screen rate
// of the coordinate, keeps the ring about u_width pixels wide (see silhouette_texture.py).
#include "lighting.glsl"
#include "sphere_map.glsl"
uniform sampler2D u_sphere;
uniform vec4 u_color;
uniform bool u_orthographic;
centroid in vec3 v_normal;
centroid in vec3 v_view_pos;
out vec4 out_color;

void main() {
    vec3 v = view_vector(v_view_pos, u_orthographic);
    float ink = texture(u_sphere, sphere_map_coord(normalize(v_normal), v)).r;
    if (ink <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * ink);
}

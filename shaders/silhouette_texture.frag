#version 330 core
// Sphere-map silhouette: ink from a mipmapped ring texture indexed by the view-space normal
// (dark where n.v -> 0), blended over the fill. The mip level, chosen from the screen rate
// of the coordinate, keeps the ring about u_width pixels wide (see silhouette_texture.py).
// The fills compiled with SILHOUETTE_TEXTURE draw the same ink in their own pass.
#include "lighting.glsl"
#include "silhouette_ink.glsl"
uniform sampler2D u_sphere;
uniform vec4 u_color;
uniform bool u_orthographic;
centroid in vec3 v_normal;
centroid in vec3 v_view_pos;
out vec4 out_color;

void main() {
    float ink = sphere_ink(u_sphere, v_normal, v_view_pos, u_orthographic);
    if (ink <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * ink);
}

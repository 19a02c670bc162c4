#version 330 core
// G-buffer for image-space edges: the view-space face normal (turned toward the eye) and the
// view depth as a fraction of the bounding-sphere diameter. The fills compiled with
// IMAGE_SPACE_GBUFFER write the same texel as their second output.
#include "lighting.glsl"
#include "gbuffer.glsl"
uniform float u_depth_near;   // view depth of the sphere's near side
uniform float u_depth_scale;  // 1 / diameter
uniform bool u_orthographic;
in vec3 v_view_pos;
out vec4 out_normal_depth;

void main() {
    out_normal_depth = normal_depth(v_view_pos, u_orthographic, u_depth_near, u_depth_scale);
}

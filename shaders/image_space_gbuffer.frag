#version 330 core
// G-buffer for image-space edges: the view-space face normal (turned toward the eye) and the
// view depth as a fraction of the bounding-sphere diameter.
#include "lighting.glsl"
uniform float u_depth_near;   // view depth of the sphere's near side
uniform float u_depth_scale;  // 1 / diameter
uniform bool u_orthographic;
in vec3 v_view_pos;
out vec4 out_normal_depth;

void main() {
    vec3 n = normalize(cross(dFdx(v_view_pos), dFdy(v_view_pos)));
    n = dot(n, view_vector(v_view_pos, u_orthographic)) < 0.0 ? -n : n;
    out_normal_depth = vec4(n, (-v_view_pos.z - u_depth_near) * u_depth_scale);
}

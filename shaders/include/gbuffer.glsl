// The image-space silhouette's G-buffer texel (renderer/raster/passes/image_space.py): the
// view-space face normal from screen derivatives of the position, turned toward the eye,
// and the view depth as a fraction of the bounding-sphere diameter. Needs lighting.glsl.
// Call from uniform control flow (derivatives).
vec4 normal_depth(vec3 view_pos, bool orthographic, float depth_near, float depth_scale) {
    vec3 n = normalize(cross(dFdx(view_pos), dFdy(view_pos)));
    n = dot(n, view_vector(view_pos, orthographic)) < 0.0 ? -n : n;
    return vec4(n, (-view_pos.z - depth_near) * depth_scale);
}

// The fill writing the G-buffer as its second output (compiled with IMAGE_SPACE_GBUFFER),
// so the surface is rasterised once for both.
#ifdef IMAGE_SPACE_GBUFFER
uniform float u_depth_near;   // view depth of the sphere's near side
uniform float u_depth_scale;  // 1 / diameter
uniform bool u_gbuffer_orthographic;
layout(location = 1) out vec4 out_normal_depth;

void write_gbuffer(vec3 view_pos) {
    out_normal_depth = normal_depth(view_pos, u_gbuffer_orthographic, u_depth_near, u_depth_scale);
}
#else
void write_gbuffer(vec3 view_pos) {
}
#endif

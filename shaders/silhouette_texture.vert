#version 330 core
// Surface for the sphere-map silhouette: view-space normal and position, interpolated at
// the centroid of the covered samples, so that under MSAA a pixel on the outline does not
// extrapolate the normal past the triangle (that would ink it at random).
uniform mat4 u_mvp;
uniform mat4 u_view;
in vec3 in_position;
in vec3 in_normal;
centroid out vec3 v_normal;
centroid out vec3 v_view_pos;

void main() {
    gl_Position = u_mvp * vec4(in_position, 1.0);
    v_normal = mat3(u_view) * in_normal;
    v_view_pos = (u_view * vec4(in_position, 1.0)).xyz;
}

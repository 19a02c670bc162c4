#version 330 core
// surface.vert for the hatch fills, plus the position in model units about the mesh's centre
// (object-space hatching slices the model with planes through it).
uniform mat4 u_mvp;
uniform mat4 u_view;
uniform vec3 u_center;
in vec3 in_position;
in vec3 in_normal;
out vec3 v_normal;
out vec3 v_object;
out vec3 v_object_normal;
out vec3 v_bary;

void main() {
    gl_Position = u_mvp * vec4(in_position, 1.0);
    v_normal = mat3(u_view) * in_normal;
    v_object = in_position - u_center;
    v_object_normal = in_normal;
    int corner = gl_VertexID % 3;
    v_bary = vec3(corner == 0, corner == 1, corner == 2);
}

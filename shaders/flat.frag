#version 330 core
// The base color, unlit.
uniform vec4 u_color;
in vec3 v_normal;
in vec3 v_view_pos;
out vec4 out_color;

void main() {
    out_color = u_color;
}

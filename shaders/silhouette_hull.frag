#version 330 core
// Inverted hull: the back faces in the line color.
uniform vec4 u_color;
out vec4 out_color;

void main() {
    out_color = u_color;
}

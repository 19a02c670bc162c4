#version 330 core
// Styled strokes: one color (straight alpha, blended over the frame).
uniform vec4 u_color;
out vec4 out_color;

void main() {
    out_color = u_color;
}

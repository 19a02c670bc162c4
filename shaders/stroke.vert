#version 330 core
// Styled strokes (triangles from the vector drawing) in framebuffer pixels, row 0 the top.
uniform vec2 u_viewport;
in vec2 in_position;

void main() {
    gl_Position = vec4(in_position.x / u_viewport.x * 2.0 - 1.0, 1.0 - in_position.y / u_viewport.y * 2.0, 0.0, 1.0);
}

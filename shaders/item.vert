#version 330 core
// Item buffer: mesh positions to clip space; the fragment stage writes the face id.
uniform mat4 u_mvp;
in vec3 in_position;

void main() {
    gl_Position = u_mvp * vec4(in_position, 1.0);
}

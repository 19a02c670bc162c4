#version 330 core
// Line endpoints to clip space; lines.geom widens each segment into a screen-space quad.
uniform mat4 u_mvp;
in vec3 in_position;

void main() {
    gl_Position = u_mvp * vec4(in_position, 1.0);
}

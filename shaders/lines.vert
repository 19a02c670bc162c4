#version 330 core
// Line endpoints to clip space; lines.geom widens each segment into a screen-space quad.
// in_shorten (0 or 1, default 0 when the buffer has no such attribute) marks an endpoint
// where the halo pass trims the thick line.
uniform mat4 u_mvp;
in vec3 in_position;
in float in_shorten;
out float v_shorten;

void main() {
    gl_Position = u_mvp * vec4(in_position, 1.0);
    v_shorten = in_shorten;
}

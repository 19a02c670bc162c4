#version 330 core
// Depth peeling: the nearest surface behind the previous layer (u_prev: its window depth per
// pixel, 1 where none) by more than u_eps; writes that window depth and the face id + 1 (the
// surface buffer is drawn in face order, so gl_PrimitiveID is the face index).
uniform sampler2D u_prev;
uniform float u_eps;
layout(location = 0) out float out_depth;
layout(location = 1) out uint out_item;

void main() {
    if (gl_FragCoord.z <= texelFetch(u_prev, ivec2(gl_FragCoord.xy), 0).r + u_eps) discard;
    out_depth = gl_FragCoord.z;
    out_item = uint(gl_PrimitiveID) + 1u;
}

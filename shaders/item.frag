#version 330 core
// Item buffer: face id + 1 per pixel (0 = background). The surface buffer is a triangle
// soup drawn as GL_TRIANGLES in face order, so gl_PrimitiveID (counted from 0 in each draw)
// plus the draw's first face (u_first: the pass draws in runs) is the face index.
uniform uint u_first;
out uint out_item;

void main() {
    out_item = uint(gl_PrimitiveID) + u_first + 1u;
}

#version 330 core
// Item buffer: face id + 1 per pixel (0 = background). The surface buffer is a triangle
// soup drawn as GL_TRIANGLES in face order, so gl_PrimitiveID is the face index.
out uint out_item;

void main() {
    out_item = uint(gl_PrimitiveID) + 1u;
}

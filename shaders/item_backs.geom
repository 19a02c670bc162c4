#version 330 core
// The item buffer's back faces that may still show once its front faces are drawn
// (renderer/gl/item_buffer.py): the fill's test (back_face_test.glsl); a triangle that may
// show is passed on with its face index as gl_PrimitiveID, which item.frag writes.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
#include "back_face_test.glsl"

void main() {
    if (!may_show()) {
        return;
    }
    for (int i = 0; i < 3; i++) {
        gl_Position = gl_in[i].gl_Position;
        gl_PrimitiveID = gl_PrimitiveIDIn;
        EmitVertex();
    }
    EndPrimitive();
}

#version 330 core
// The fill's back faces that may still show once the front faces are drawn
// (renderer/raster/passes/back_faces.py): a triangle is passed on unchanged unless it is
// clearly front-facing (culled anyway) or its nearest corner lies behind the farthest depth
// the front faces left anywhere under it (u_grid: the max-depth grid, all levels), which
// its fragments (no nearer than that corner, pushed back by the offset) would all fail.
// With WIRE_EDGES the inked sides (wire_edges.glsl) pass through too.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 vs_normal[];
in vec3 vs_view_pos[];
out vec3 v_normal;
out vec3 v_view_pos;
#ifdef WIRE_EDGES
noperspective in vec3 vs_wire_bary[];
flat in uint vs_wire_sides[];
flat in uvec3 vs_wire_fans[];
noperspective out vec3 v_wire_bary;
flat out uint v_wire_sides;
flat out uvec3 v_wire_fans;
#endif
#include "back_face_test.glsl"

void main() {
    if (!may_show()) {
        return;
    }
    for (int i = 0; i < 3; i++) {
        gl_Position = gl_in[i].gl_Position;
        v_normal = vs_normal[i];
        v_view_pos = vs_view_pos[i];
#ifdef WIRE_EDGES
        v_wire_bary = vs_wire_bary[i];
        v_wire_sides = vs_wire_sides[i];
        v_wire_fans = vs_wire_fans[i];
#endif
        EmitVertex();
    }
    EndPrimitive();
}

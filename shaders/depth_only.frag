#version 330 core
// Depth prepass (fill mode none, hidden-line step 1): the pass masks color writes.
// With the texture wireframe the lines are this pass's only color, blended over the background.
#include "wire_texture.glsl"
in vec3 v_normal;
in vec3 v_view_pos;
out vec4 out_color;

void main() {
#ifdef WIRE_TEXTURE
    out_color = vec4(u_wire_color.rgb, wire_coverage());
#else
    out_color = vec4(0.0);
#endif
}

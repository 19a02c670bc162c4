// Wireframe by 1D line texture (the lecture's multi-texture method, one pass, no z conflict).
// Each triangle corner carries a barycentric coordinate (v_bary, from gl_VertexID in
// surface.vert); the distance in pixels to the nearest edge, divided by u_wire_reach, is
// the coordinate into a 1D ramp whose dark end is the line. The ramp modulates the shading:
// mix(shade, line color, ramp), i.e. shade x (1 - ramp) for black lines.
#ifdef WIRE_EDGES
#include "wire_edges.glsl"
#elif defined(WIRE_TEXTURE)
uniform sampler2D u_wire_ramp;
uniform vec4 u_wire_color;
uniform float u_wire_reach;  // pixels covered by the ramp's [0, 1]
in vec3 v_bary;

float wire_coverage() {
    vec3 d = v_bary / max(fwidth(v_bary), vec3(1e-6));
    float px = min(min(d.x, d.y), d.z);
    return textureLod(u_wire_ramp, vec2(px / u_wire_reach, 0.5), 0.0).r * u_wire_color.a;  // no mipmaps
}

vec4 apply_wire(vec4 color) {
    float k = wire_coverage();
    return vec4(mix(color.rgb, u_wire_color.rgb, k), max(color.a, k));
}
#else
vec4 apply_wire(vec4 color) {
    return color;
}
#endif

#version 330 core
// Antialiased stroke with round caps, from the quad coordinates of lines.geom;
// dashed when u_dash > 0 (see line_stroke.glsl).
// BLEND_ONLY (the ``lines_blend`` program): for passes that blend "over" and write no depth
// or stencil, where a fragment of zero coverage (alpha 0) leaves its pixel as it was. Such a
// shader never discards, so llvmpipe tests depth before shading (early z) and skips the
// fragments the surface hides: most of a back-face line's quad.
#include "line_stroke.glsl"
uniform vec4 u_color;
in vec2 v_coord;
flat in float v_length;
out vec4 out_color;

void main() {
    float coverage = line_coverage(v_coord, v_length);
#ifndef BLEND_ONLY
    if (coverage <= 0.0) discard;
#endif
    out_color = vec4(u_color.rgb, u_color.a * coverage);
}

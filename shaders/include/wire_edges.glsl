// The polygon-offset wireframe's edges inked by the fill itself (one pass; see
// renderer/raster/passes/wire_edges.py). Each fragment composites, over its shade, the
// coverage of its own triangle's sides that the frame inks here (v_wire_sides, bit s: side
// s = corners (s, s + 1 mod 3)) exactly as lines.frag's quad over the fill would: the same
// distance to the segment (round caps), the same ramp (line_aa.glsl), the same "over"
// blend (rgb over, alpha accumulating). The corners' window positions come from the
// screen-linear barycentrics and their derivatives; a side that the frame leaves out is
// drawn by the line pass as a quad.
#include "line_aa.glsl"
uniform vec4 u_wire_color;
uniform float u_wire_width;  // pixels of the framebuffer
noperspective in vec3 v_wire_bary;
flat in uint v_wire_sides;
flat in uvec3 v_wire_fans;  // per corner: the other inked edges at its vertex

float side_coverage(vec2 p, vec2 a, vec2 b) {
    vec2 d = b - a;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 q = p - a;
    float x = dot(q, dir);
    float y = dot(q, vec2(-dir.y, dir.x));
    float along = max(max(-x, x - len), 0.0);
    return stroke_coverage(length(vec2(along, y)), 0.5 * u_wire_width);
}

vec4 ink_side(vec4 color, float coverage) {
    float k = u_wire_color.a * coverage;
    return vec4(mix(color.rgb, u_wire_color.rgb, k), k + color.a * (1.0 - k));
}

vec4 apply_wire(vec4 color) {
    if (v_wire_sides == 0u) return color;
    vec2 b = v_wire_bary.xy;
    mat2 to_window = inverse(mat2(dFdx(b), dFdy(b)));  // d(x, y) / d(b0, b1)
    vec2 p = gl_FragCoord.xy;
    vec2 c0 = p + to_window * (vec2(1.0, 0.0) - b);
    vec2 c1 = p + to_window * (vec2(0.0, 1.0) - b);
    vec2 c2 = p - to_window * b;
    if ((v_wire_sides & 1u) != 0u) color = ink_side(color, side_coverage(p, c0, c1));
    if ((v_wire_sides & 2u) != 0u) color = ink_side(color, side_coverage(p, c1, c2));
    if ((v_wire_sides & 4u) != 0u) color = ink_side(color, side_coverage(p, c2, c0));
    // the round caps of the other faces' inked edges at each corner, each as one more
    // blend of the coverage at the corner's distance (no edge through a corner is farther)
    vec3 fans = vec3(v_wire_fans);
    vec3 k = u_wire_color.a * vec3(stroke_coverage(length(p - c0), 0.5 * u_wire_width),
                                   stroke_coverage(length(p - c1), 0.5 * u_wire_width),
                                   stroke_coverage(length(p - c2), 0.5 * u_wire_width));
    vec3 keep = pow(vec3(1.0) - k, fans);
    float left = keep.x * keep.y * keep.z;
    return vec4(mix(u_wire_color.rgb, color.rgb, left), 1.0 - (1.0 - color.a) * left);
}

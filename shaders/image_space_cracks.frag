#version 330 core
// Discontinuities between each pixel and its right (bit 0) and upper (bit 1) neighbours,
// for the 4 x 4 pixels of one block: this fragment is block gl_FragCoord.xy of a target a
// quarter of the frame's size each way, and writes the 32 flags as one word, pixel (i, j)
// of the block (0..3 each) at bits 2 (4 j + i) and 2 (4 j + i) + 1.
//
// A discontinuity is object against background (w < 0), a normal turn over the threshold
// (between two object pixels), or a depth jump. A jump is measured against the surface on either side extrapolated
// linearly across the crack (the smaller of the two misses), so a plane seen at a grazing
// angle, whose depth steps a lot from pixel to pixel but steadily, is no contour.
uniform sampler2D u_gbuffer;
uniform float u_depth_threshold;  // fraction of the bounding-sphere diameter
uniform float u_cos_normal;       // cos(normal threshold)
out uint out_cracks;

vec4 at(ivec2 p) {
    return texelFetch(u_gbuffer, clamp(p, ivec2(0), textureSize(u_gbuffer, 0) - 1), 0);
}

// Pair a (pixel p), b (p + step): 1 in `edge` for a discontinuity decided by the cheap tests,
// 1 in `open` for a depth jump that the extrapolation (miss) must confirm; computed for
// all 32 pairs of the block without branching, so the block's lanes stay together.
void classify(vec4 a, vec4 b, uint bit, inout uint edge, inout uint open) {
    bool ia = a.w >= 0.0;
    bool ib = b.w >= 0.0;
    bool both = ia && ib;
    bool turn = dot(a.xyz, b.xyz) < u_cos_normal;
    bool jump = abs(b.w - a.w) > u_depth_threshold;
    edge |= uint(ia != ib || (both && turn)) << bit;
    open |= uint(both && !turn && jump) << bit;
}

// The depth jump between a (pixel p) and b (p + step) measured against each side's surface
// extrapolated across: the pixels beyond them on the same line, fetched here (few pairs).
uint missed(vec4 a, vec4 b, ivec2 p, ivec2 step) {
    float jump = abs(b.w - a.w);
    vec4 a0 = at(p - step);
    vec4 b1 = at(p + 2 * step);
    float miss_a = a0.w >= 0.0 ? abs(b.w - (2.0 * a.w - a0.w)) : jump;
    float miss_b = b1.w >= 0.0 ? abs(a.w - (2.0 * b.w - b1.w)) : jump;
    return min(miss_a, miss_b) > u_depth_threshold ? 1u : 0u;
}

void main() {
    ivec2 base = ivec2(gl_FragCoord.xy) * 4;
    vec4 g[25];  // the block's pixels and one more column and row: g[5 j + i] at base + (i, j)
    for (int j = 0; j < 5; ++j) {
        for (int i = 0; i < 5; ++i) {
            g[5 * j + i] = at(base + ivec2(i, j));
        }
    }
    uint edge = 0u;
    uint open = 0u;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            int k = 5 * j + i;
            uint bit = uint(2 * (4 * j + i));
            classify(g[k], g[k + 1], bit, edge, open);
            classify(g[k], g[k + 5], bit + 1u, edge, open);
        }
    }
    if (open != 0u) {
        for (int n = 0; n < 32; ++n) {
            if (((open >> uint(n)) & 1u) == 0u) continue;
            int i = (n >> 1) & 3;
            int j = n >> 3;
            ivec2 step = (n & 1) == 0 ? ivec2(1, 0) : ivec2(0, 1);
            ivec2 p = base + ivec2(i, j);
            edge |= missed(at(p), at(p + step), p, step) << uint(n);
        }
    }
    out_cracks = edge;
}

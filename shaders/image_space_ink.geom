#version 330 core
// Quads over the crack words (4 x 4 pixels each) of one group of 2 x 2 words, v_group,
// that have a crack flagged within u_reach pixels of their own (the union of their pixels'
// windows, which lies in the words u_span = ceil(u_reach / 4) or fewer from theirs).
// Elsewhere the ink would drop every pixel, so no fragment is made there at all: the ink
// runs near the lines only. Most groups lie far from any line and are passed over after one
// look at the words around them.
layout(points) in;
layout(triangle_strip, max_vertices = 16) out;
uniform usampler2D u_cracks;
uniform int u_reach;  // pixels
uniform int u_span;   // words: ceil(u_reach / 4)
uniform vec2 u_viewport;  // frame size in pixels
flat in ivec2 v_group[];

#include "crack_words.glsl"

const int GROUP = 2;  // words per group, each way (image_space.py's _GROUP)

// OR of the words in [lo, hi], clamped to the texture.
uint any_in(ivec2 lo, ivec2 hi) {
    ivec2 last = textureSize(u_cracks, 0) - 1;
    lo = clamp(lo, ivec2(0), last);
    hi = clamp(hi, ivec2(0), last);
    uint any = 0u;
    for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
            any |= texelFetch(u_cracks, ivec2(x, y), 0).r;
        }
    }
    return any;
}

// Whether a crack is flagged within u_reach pixels of word b's 4 x 4 pixels.
bool ink_near(ivec2 b) {
    ivec2 last = textureSize(u_cracks, 0) - 1;
    ivec2 lo = max(b - u_span, ivec2(0));
    ivec2 hi = min(b + u_span, last);
    for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
            ivec2 d = 4 * (ivec2(x, y) - b);  // word (x, y)'s first pixel, from b's
            // its pixels within [-u_reach, 3 + u_reach] of b's first one, in its own frame
            ivec2 from = clamp(-u_reach - d, ivec2(0), ivec2(4));
            ivec2 to = clamp(3 + u_reach - d, ivec2(-1), ivec2(3));
            if ((texelFetch(u_cracks, ivec2(x, y), 0).r & pixel_mask(from, to)) != 0u) return true;
        }
    }
    return false;
}

void main() {
    ivec2 first = v_group[0] * GROUP;
    if (any_in(first - u_span, first + (GROUP - 1) + u_span) == 0u) return;
    for (int j = 0; j < GROUP; ++j) {
        for (int i = 0; i < GROUP; ++i) {
            ivec2 b = first + ivec2(i, j);
            if (!ink_near(b)) continue;
            vec2 p0 = vec2(b * 4) / u_viewport * 2.0 - 1.0;
            vec2 p1 = vec2(b * 4 + 4) / u_viewport * 2.0 - 1.0;
            gl_Position = vec4(p0.x, p0.y, 0.0, 1.0);
            EmitVertex();
            gl_Position = vec4(p1.x, p0.y, 0.0, 1.0);
            EmitVertex();
            gl_Position = vec4(p0.x, p1.y, 0.0, 1.0);
            EmitVertex();
            gl_Position = vec4(p1.x, p1.y, 0.0, 1.0);
            EmitVertex();
            EndPrimitive();
        }
    }
}

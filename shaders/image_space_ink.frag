#version 330 core
// Ink within u_half_width pixels of a flagged crack. The crack right of pixel q is the unit
// segment x = q.x + 1/2, |y - q.y| <= 1/2 (above: the same, transposed); coverage is a
// one-pixel ramp on the distance to the nearest one, as line_aa.glsl's strokes.
// The flags come in words of 4 x 4 pixels (image_space_cracks.frag): the window of
// 2 u_reach + 1 pixels spans a few of them, words with no flag in it are passed over, and only the
// words with a crack near are drawn at all (image_space_ink.geom).
#include "line_aa.glsl"
#include "crack_words.glsl"
uniform usampler2D u_cracks;
uniform float u_half_width;  // pixels
uniform int u_reach;         // pixels searched each side: ceil(u_half_width + 1/2)
uniform ivec2 u_last;        // the frame's last pixel (size - 1)
uniform vec4 u_color;
out vec4 out_color;

uint word_at(ivec2 block) {
    return texelFetch(u_cracks, block, 0).r;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 lo = clamp(p - u_reach, ivec2(0), u_last);
    ivec2 hi = clamp(p + u_reach, ivec2(0), u_last);
    ivec2 b0 = lo >> 2;
    ivec2 b1 = hi >> 2;
    // Squared distances, one square root at the end (sqrt is monotonic: the same minimum).
    float best = 1e18;
    for (int by = b0.y; by <= b1.y; ++by) {
        for (int bx = b0.x; bx <= b1.x; ++bx) {
            ivec2 q0 = max(ivec2(bx, by) * 4, lo);
            ivec2 q1 = min(ivec2(bx, by) * 4 + 3, hi);
            uint word = word_at(ivec2(bx, by)) & pixel_mask(q0 & 3, q1 & 3);
            if (word == 0u) continue;  // no crack of this word in the window
            for (int y = q0.y; y <= q1.y; ++y) {
                for (int x = q0.x; x <= q1.x; ++x) {
                    uint flags = word >> uint(2 * (4 * (y & 3) + (x & 3)));
                    vec2 d = vec2(x - p.x, y - p.y);
                    vec2 right = vec2(abs(d.x + 0.5), max(abs(d.y) - 0.5, 0.0));
                    vec2 up = vec2(max(abs(d.x) - 0.5, 0.0), abs(d.y + 0.5));
                    if ((flags & 1u) != 0u) best = min(best, dot(right, right));
                    if ((flags & 2u) != 0u) best = min(best, dot(up, up));
                }
            }
        }
    }
    float coverage = stroke_coverage(sqrt(best), u_half_width);
    if (coverage <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * coverage);
}

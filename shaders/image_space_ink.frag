#version 330 core
// Ink within u_half_width pixels of a flagged crack. The crack right of pixel q is the unit
// segment x = q.x + 1/2, |y - q.y| <= 1/2 (above: the same, transposed); coverage is a
// one-pixel ramp on the distance to the nearest one, as line_aa.glsl's strokes.
// Pixels whose window holds no crack at all are dropped first, from mip level u_skip_level
// (texels at least 2 u_reach pixels wide, so the window spans at most 2 x 2 of them).
#include "line_aa.glsl"
uniform sampler2D u_cracks;
uniform float u_half_width;  // pixels
uniform int u_reach;         // pixels searched each side: ceil(u_half_width + 1/2)
uniform int u_skip_level;    // -1: no skipping
uniform vec4 u_color;
out vec4 out_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_cracks, 0) - 1;
    ivec2 lo = clamp(p - u_reach, ivec2(0), last);
    ivec2 hi = clamp(p + u_reach, ivec2(0), last);
    if (u_skip_level >= 0) {
        ivec2 a = lo >> u_skip_level;
        ivec2 b = hi >> u_skip_level;
        vec2 any = texelFetch(u_cracks, a, u_skip_level).rg + texelFetch(u_cracks, b, u_skip_level).rg
                 + texelFetch(u_cracks, ivec2(a.x, b.y), u_skip_level).rg
                 + texelFetch(u_cracks, ivec2(b.x, a.y), u_skip_level).rg;
        if (any.r + any.g <= 0.0) discard;
    }
    // Squared distances, one square root at the end (sqrt is monotonic: the same minimum).
    float best = 1e18;
    for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
            vec2 c = texelFetch(u_cracks, ivec2(x, y), 0).rg;
            vec2 d = vec2(x - p.x, y - p.y);
            vec2 right = vec2(abs(d.x + 0.5), max(abs(d.y) - 0.5, 0.0));
            vec2 up = vec2(max(abs(d.x) - 0.5, 0.0), abs(d.y + 0.5));
            if (c.r > 0.5) best = min(best, dot(right, right));
            if (c.g > 0.5) best = min(best, dot(up, up));
        }
    }
    float coverage = stroke_coverage(sqrt(best), u_half_width);
    if (coverage <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * coverage);
}

#version 330 core
// Expands a segment into a quad `u_width` pixels wide plus `u_feather` px each side (the
// antialiased fringe: the coverage ramp ends 1/2 px past the half width, so 1/2 px holds
// every pixel centre it reaches; under MSAA 1 px, so every covered sample of such a pixel is
// inside the quad),
// extended by half the width past each end for round caps, after trimming `u_shorten`
// pixels off each end marked by v_shorten (halo depth pass: keeps corners where lines meet).
// v_coord: (distance along the kept segment from its start, signed distance across), pixels.
// With u_cull, a quad the frame's depth hides at every pixel it could touch is not emitted
// (occlusion.glsl).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport;     // target size in pixels
uniform float u_width;       // pixels
uniform float u_shorten;     // pixels trimmed at each marked end
uniform float u_feather;     // pixels past the half width
in float v_shorten[];
uniform float u_depth_bias;  // NDC z pulled toward the viewer
out vec2 v_coord;
flat out float v_length;

#include "clip_segment.glsl"
#include "occlusion.glsl"

void main() {
    vec4 a = gl_in[0].gl_Position;
    vec4 b = gl_in[1].gl_Position;
    if (!clip_near(a, b)) return;
    vec3 na = a.xyz / a.w;
    vec3 nb = b.xyz / b.w;
    vec2 sa = (na.xy * 0.5 + 0.5) * u_viewport;
    vec2 sb = (nb.xy * 0.5 + 0.5) * u_viewport;
    vec2 d = sb - sa;
    float full = length(d);
    vec2 dir = full > 1e-6 ? d / full : vec2(1.0, 0.0);
    float t0 = 0.0;
    float t1 = full;
    float cut0 = u_shorten * v_shorten[0];
    float cut1 = u_shorten * v_shorten[1];
    if (cut0 + cut1 > 0.0) {
        if (full <= cut0 + cut1) return;
        t0 = cut0;
        t1 = full - cut1;
    }
    vec2 nrm = vec2(-dir.y, dir.x);
    float r = 0.5 * u_width + u_feather;
    float len = t1 - t0;
    v_length = len;
    vec2 corner[4] = vec2[](vec2(-r, -r), vec2(-r, r), vec2(len + r, -r), vec2(len + r, r));
    vec2 s[4];
    float z[4];
    for (int i = 0; i < 4; ++i) {
        float along = t0 + corner[i].x;
        // Depth extrapolated along the segment (not clamped at the ends), so quads of any
        // width over the same segment agree exactly on depth, caps included.
        float t = along / max(full, 1e-6);
        z[i] = mix(na.z, nb.z, t) - u_depth_bias;
        s[i] = sa + dir * along + nrm * corner[i].y;
    }
    vec2 lo = min(min(s[0], s[1]), min(s[2], s[3]));
    vec2 hi = max(max(s[0], s[1]), max(s[2], s[3]));
    float near = min(min(z[0], z[1]), min(z[2], z[3])) * 0.5 + 0.5;  // window depth
    if (occluded(lo, hi, near, 0.5 * abs(nb.z - na.z) / max(full, 1e-6))) return;
    for (int i = 0; i < 4; ++i) {
        v_coord = corner[i];
        gl_Position = vec4(s[i] / u_viewport * 2.0 - 1.0, z[i], 1.0);
        EmitVertex();
    }
    EndPrimitive();
}

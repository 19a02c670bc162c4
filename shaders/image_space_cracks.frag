#version 330 core
// Discontinuities between this pixel and its right (r) and upper (g) neighbours: object
// against background (w < 0), a normal turn over the threshold, or a depth jump. A jump is
// measured against the surface on either side extrapolated linearly across the crack (the
// smaller of the two misses), so a plane seen at a grazing angle, whose depth steps a lot
// from pixel to pixel but steadily, is no contour.
uniform sampler2D u_gbuffer;
uniform float u_depth_threshold;  // fraction of the bounding-sphere diameter
uniform float u_cos_normal;       // cos(normal threshold)
out vec2 out_cracks;

vec4 at(ivec2 p) {
    return texelFetch(u_gbuffer, clamp(p, ivec2(0), textureSize(u_gbuffer, 0) - 1), 0);
}

// Crack between a (at pixel p) and b (at p + step); the pixels beyond them on the same line
// are fetched only when the cheaper tests leave it open.
float crack(vec4 a, vec4 b, ivec2 p, ivec2 step) {
    bool ia = a.w >= 0.0;
    bool ib = b.w >= 0.0;
    if (ia != ib) return 1.0;
    if (!ia) return 0.0;
    if (dot(a.xyz, b.xyz) < u_cos_normal) return 1.0;
    float jump = abs(b.w - a.w);
    if (jump <= u_depth_threshold) return 0.0;
    vec4 a0 = at(p - step);
    vec4 b1 = at(p + 2 * step);
    float miss_a = a0.w >= 0.0 ? abs(b.w - (2.0 * a.w - a0.w)) : jump;
    float miss_b = b1.w >= 0.0 ? abs(a.w - (2.0 * b.w - b1.w)) : jump;
    return min(miss_a, miss_b) > u_depth_threshold ? 1.0 : 0.0;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 here = at(p);
    ivec2 x = ivec2(1, 0);
    ivec2 y = ivec2(0, 1);
    out_cracks = vec2(crack(here, at(p + x), p, x), crack(here, at(p + y), p, y));
}

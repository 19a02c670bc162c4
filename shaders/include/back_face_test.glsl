// The back-face test of renderer/raster/passes/back_faces.py, for a geometry shader over
// triangles: may_show() is false for a triangle that is clearly front-facing (culled anyway)
// or whose nearest corner lies behind the farthest depth the front faces left anywhere
// under it (u_grid: the max-depth grid, all levels), which its fragments (no nearer than
// that corner; pushed back by an offset, if any, never pulled forward) would all fail.
// Two users: the fill's back faces (back_faces.geom) and the item buffer's (item_backs.geom).
uniform sampler2D u_grid;
uniform vec2 u_size;  // framebuffer pixels
uniform int u_top;    // the grid's last level, one texel
const int CELL = 4;   // pixels per level-0 texel, each way (depth_max.frag's BLOCK in the depth_grid programs)
const float SLACK = 1e-6;  // depth: > 16 steps of the 24-bit buffer, and float rounding

bool may_show() {
    vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position, p2 = gl_in[2].gl_Position;
    if (min(min(p0.w, p1.w), p2.w) <= 0.0) {
        return true;  // a corner behind the eye: its projection is no box of its corners
    }
    vec3 a = p0.xyz / p0.w, b = p1.xyz / p1.w, c = p2.xyz / p2.w;
    vec2 wa = (a.xy * 0.5 + 0.5) * u_size, wb = (b.xy * 0.5 + 0.5) * u_size, wc = (c.xy * 0.5 + 0.5) * u_size;
    vec2 e1 = wb - wa, e2 = wc - wa;
    // counter-clockwise by far more than snapping the corners to 1/256 px can turn: front
    if (e1.x * e2.y - e1.y * e2.x > 0.02 * (length(e1) + length(e2)) + 1e-4) {
        return false;
    }
    float near = min(min(a.z, b.z), c.z) * 0.5 + 0.5;
    vec2 lo = clamp(min(min(wa, wb), wc) - 1.0, vec2(0.0), u_size - 1.0);
    vec2 hi = clamp(max(max(wa, wb), wc) + 1.0, vec2(0.0), u_size - 1.0);
    ivec2 c0 = ivec2(lo) / CELL, c1 = ivec2(hi) / CELL;
    int level = 0;
    while (level < u_top && (c1.x - c0.x > 1 || c1.y - c0.y > 1)) {
        c0 /= 2;
        c1 /= 2;
        level++;
    }
    float far = max(max(texelFetch(u_grid, c0, level).r, texelFetch(u_grid, ivec2(c1.x, c0.y), level).r),
                    max(texelFetch(u_grid, ivec2(c0.x, c1.y), level).r, texelFetch(u_grid, c1, level).r));
    return near <= far + SLACK;
}

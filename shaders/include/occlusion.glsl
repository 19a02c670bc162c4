// Occlusion culling of line quads against the frame's depth (renderer/raster/passes/occlusion.py).
// Tile (i, j) of u_tiles holds the farthest depth stored in pixels [T i, T i + T) x [T j, T j + T)
// (T = OCCLUSION_TILE) after the surface was drawn; later passes only ever write nearer depths.
// A quad none of whose fragments can be nearer than that, over every tile its pixels can lie
// in, fails a `<` or `<=` depth test at every pixel: dropping it changes nothing drawn.
#define OCCLUSION_TILE 8
#define OCCLUSION_SPAN 4  // quads spanning more tiles than this either way are drawn untested

// Bounds on what moves a fragment's depth below its quad's corners: the minimum resolvable
// difference of a 24-bit depth buffer (2^-24) taken 4x over, for the polygon offset's units;
// and 16 steps of 24-bit depth for rounding (interpolation, the fixed-point conversion).
const float OCCLUSION_MRD = 1.0 / 4194304.0;
const float OCCLUSION_SLACK = 1.0 / 1048576.0;

uniform sampler2D u_tiles;
uniform bool u_cull;    // test at all (the pass's depth test is `<` or `<=`, the tiles are this frame's)
uniform vec2 u_offset;  // the pass's polygon offset (factor, units)

// lo, hi: the quad's window-space bounding box (pixels); near: its least window depth over
// its corners; slope: the largest window-depth change per pixel across it.
bool occluded(vec2 lo, vec2 hi, float near, float slope) {
    if (!u_cull) return false;
    // glPolygonOffset adds factor * m + units * r, m <= sqrt(2) * slope (any of the spec's
    // approximations of the depth slope): only negative terms can bring a fragment nearer.
    float pull = (u_offset.x < 0.0 ? u_offset.x * 1.5 * slope : 0.0) + min(u_offset.y, 0.0) * OCCLUSION_MRD;
    float z = near + pull - OCCLUSION_SLACK;
    ivec2 last = textureSize(u_tiles, 0) - 1;
    // every pixel whose centre the quad can cover, a pixel of slack each way
    ivec2 t0 = max(ivec2(floor((lo - 1.0) / float(OCCLUSION_TILE))), ivec2(0));
    ivec2 t1 = min(ivec2(floor((hi + 1.0) / float(OCCLUSION_TILE))), last);
    if (any(greaterThan(t1 - t0, ivec2(OCCLUSION_SPAN - 1)))) return false;
    for (int y = t0.y; y <= t1.y; ++y) {
        for (int x = t0.x; x <= t1.x; ++x) {
            if (texelFetch(u_tiles, ivec2(x, y), 0).r >= z) return false;
        }
    }
    return true;  // also a quad wholly outside the frame: no pixel to draw
}

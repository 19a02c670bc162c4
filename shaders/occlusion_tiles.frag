#version 330 core
#extension GL_ARB_texture_gather : enable
// Occlusion tiles: this fragment is tile gl_FragCoord.xy of a target 1/OCCLUSION_TILE the
// frame's size each way (rounded up), and writes the farthest depth the frame's depth buffer
// holds in the tile's pixels. See include/occlusion.glsl.
#include "occlusion.glsl"
uniform sampler2D u_depth;  // the frame's depth-stencil texture (its depth), clamped to edge
out float out_far;

void main() {
    ivec2 base = ivec2(gl_FragCoord.xy) * OCCLUSION_TILE;
    float far = 0.0;
#ifdef GL_ARB_texture_gather
    // the 2 x 2 texels round each texel corner base + (x + 1, y + 1): a quarter of the fetches
    // (past the frame's edge, clamping repeats texels of the same tile)
    vec2 size = vec2(textureSize(u_depth, 0));
    for (int y = 0; y < OCCLUSION_TILE; y += 2) {
        for (int x = 0; x < OCCLUSION_TILE; x += 2) {
            vec4 d = textureGather(u_depth, vec2(base + ivec2(x + 1, y + 1)) / size);
            far = max(far, max(max(d.x, d.y), max(d.z, d.w)));
        }
    }
#else
    ivec2 end = min(base + OCCLUSION_TILE, textureSize(u_depth, 0));
    for (int y = base.y; y < end.y; ++y) {
        for (int x = base.x; x < end.x; ++x) {
            far = max(far, texelFetch(u_depth, ivec2(x, y), 0).r);
        }
    }
#endif
    out_far = far;
}

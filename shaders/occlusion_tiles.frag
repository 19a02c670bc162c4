#version 330 core
#extension GL_ARB_texture_gather : enable
// Occlusion tiles: this fragment is tile gl_FragCoord.xy of a target 1/OCCLUSION_TILE the
// frame's size each way (rounded up), and writes the farthest depth the frame's depth buffer
// holds in the tile's pixels (under MULTISAMPLE, over every sample). See include/occlusion.glsl.
#include "occlusion.glsl"
#ifdef MULTISAMPLE
uniform sampler2DMS u_depth;  // MULTISAMPLE: its sample count
#else
uniform sampler2D u_depth;  // the frame's depth-stencil texture (its depth), clamped to edge
#endif
out float out_far;

void main() {
    ivec2 base = ivec2(gl_FragCoord.xy) * OCCLUSION_TILE;
    float far = 0.0;
    // Fixed bounds (the loops unroll); past the frame's edge, clamping repeats texels of the
    // same tile.
#if defined(MULTISAMPLE)
    ivec2 last = textureSize(u_depth) - 1;
    for (int y = 0; y < OCCLUSION_TILE; ++y) {
        for (int x = 0; x < OCCLUSION_TILE; ++x) {
            ivec2 p = min(base + ivec2(x, y), last);
            for (int s = 0; s < MULTISAMPLE; ++s) {
                far = max(far, texelFetch(u_depth, p, s).r);
            }
        }
    }
#elif defined(GL_ARB_texture_gather)
    // the 2 x 2 texels round each texel corner base + (x + 1, y + 1): a quarter of the fetches
    vec2 size = vec2(textureSize(u_depth, 0));
    for (int y = 0; y < OCCLUSION_TILE; y += 2) {
        for (int x = 0; x < OCCLUSION_TILE; x += 2) {
            vec4 d = textureGather(u_depth, vec2(base + ivec2(x + 1, y + 1)) / size);
            far = max(far, max(max(d.x, d.y), max(d.z, d.w)));
        }
    }
#else
    ivec2 last = textureSize(u_depth, 0) - 1;
    for (int y = 0; y < OCCLUSION_TILE; ++y) {
        for (int x = 0; x < OCCLUSION_TILE; ++x) {
            far = max(far, texelFetch(u_depth, min(base + ivec2(x, y), last), 0).r);
        }
    }
#endif
    out_far = far;
}

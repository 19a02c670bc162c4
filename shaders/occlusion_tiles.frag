#version 330 core
// Occlusion tiles: this fragment is tile gl_FragCoord.xy of a target 1/OCCLUSION_TILE the
// frame's size each way (rounded up), and writes the farthest depth the frame's depth buffer
// holds in the tile's pixels (those inside the frame). See include/occlusion.glsl.
#include "occlusion.glsl"
uniform sampler2D u_depth;  // the frame's depth-stencil texture: its depth, [0, 1]
out float out_far;

void main() {
    ivec2 size = textureSize(u_depth, 0);
    ivec2 base = ivec2(gl_FragCoord.xy) * OCCLUSION_TILE;
    ivec2 end = min(base + OCCLUSION_TILE, size);
    float far = 0.0;
    for (int y = base.y; y < end.y; ++y) {
        for (int x = base.x; x < end.x; ++x) {
            far = max(far, texelFetch(u_depth, ivec2(x, y), 0).r);
        }
    }
    out_far = far;
}

#version 330 core
#extension GL_ARB_texture_gather : enable
// The farthest depth of each BLOCK x BLOCK pixel block of the frame's depth buffer (under
// MULTISAMPLE, its sample count, over every sample): this fragment is block
// gl_FragCoord.xy. Past the frame's edge the reads are clamped, repeating the edge's texels,
// so a block never holds less than the pixels it stands for. Two users: the line passes'
// occlusion tiles (BLOCK 8, renderer/raster/passes/occlusion.py, include/occlusion.glsl) and
// level 0 of the back-face test's max-depth grid (BLOCK 4, renderer/raster/passes/back_faces.py).
#ifdef MULTISAMPLE
uniform sampler2DMS u_depth;
#else
uniform sampler2D u_depth;  // the frame's depth-stencil texture (its depth), nearest, clamped to edge
#endif
out float out_far;

void main() {
    ivec2 base = ivec2(gl_FragCoord.xy) * BLOCK;
    float far = 0.0;
    // fixed bounds: the loops unroll
#if defined(MULTISAMPLE)
    ivec2 last = textureSize(u_depth) - 1;
    for (int y = 0; y < BLOCK; ++y) {
        for (int x = 0; x < BLOCK; ++x) {
            ivec2 p = min(base + ivec2(x, y), last);
            for (int s = 0; s < MULTISAMPLE; ++s) {
                far = max(far, texelFetch(u_depth, p, s).r);
            }
        }
    }
#elif defined(GL_ARB_texture_gather)
    // the 2 x 2 texels round each texel corner base + (x + 1, y + 1): a quarter of the fetches
    vec2 size = vec2(textureSize(u_depth, 0));
    for (int y = 0; y < BLOCK; y += 2) {
        for (int x = 0; x < BLOCK; x += 2) {
            vec4 d = textureGather(u_depth, vec2(base + ivec2(x + 1, y + 1)) / size);
            far = max(far, max(max(d.x, d.y), max(d.z, d.w)));
        }
    }
#else
    ivec2 last = textureSize(u_depth, 0) - 1;
    for (int y = 0; y < BLOCK; ++y) {
        for (int x = 0; x < BLOCK; ++x) {
            far = max(far, texelFetch(u_depth, min(base + ivec2(x, y), last), 0).r);
        }
    }
#endif
    out_far = far;
}

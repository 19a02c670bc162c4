#version 330 core
#extension GL_ARB_texture_gather : enable
// Level 0 of the max-depth grid (renderer/raster/passes/back_faces.py): the farthest depth
// of the CELL x CELL pixels under each texel (with MULTISAMPLE: of every sample of them).
// Texels past the frame's edge repeat its edge (clamped reads): never less than what they
// stand for.
#ifdef MULTISAMPLE
uniform sampler2DMS u_depth;
uniform int u_samples;
#else
uniform sampler2D u_depth;  // the frame's depth-stencil buffer: depth, nearest, clamped
#endif
uniform vec2 u_size;        // its pixels
layout(location = 0) out float out_depth;
const int CELL = 4;  // back_faces.geom

void main() {
    ivec2 base = ivec2(gl_FragCoord.xy) * CELL;
    float m = 0.0;
#if defined(MULTISAMPLE)
    ivec2 last = ivec2(u_size) - 1;
    for (int y = 0; y < CELL; y++) {
        for (int x = 0; x < CELL; x++) {
            ivec2 p = min(base + ivec2(x, y), last);
            for (int s = 0; s < u_samples; s++) {
                m = max(m, texelFetch(u_depth, p, s).r);
            }
        }
    }
#elif defined(GL_ARB_texture_gather)
    for (int y = 0; y < CELL; y += 2) {
        for (int x = 0; x < CELL; x += 2) {
            // the 2 x 2 texels around the corner they share
            vec4 g = textureGather(u_depth, (vec2(base + ivec2(x, y)) + 1.0) / u_size);
            m = max(m, max(max(g.x, g.y), max(g.z, g.w)));
        }
    }
#else
    ivec2 last = ivec2(u_size) - 1;
    for (int y = 0; y < CELL; y++) {
        for (int x = 0; x < CELL; x++) {
            m = max(m, texelFetch(u_depth, min(base + ivec2(x, y), last), 0).r);
        }
    }
#endif
    out_depth = m;
}

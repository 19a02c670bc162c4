#version 330 core
// One level of the max-depth grid from the one below (renderer/raster/passes/back_faces.py):
// the farthest of its 2 x 2 texels. The level below is the only one sampled (base level).
uniform sampler2D u_below;
layout(location = 0) out float out_depth;

void main() {
    ivec2 b = ivec2(gl_FragCoord.xy) * 2;
    out_depth = max(max(texelFetch(u_below, b, 0).r, texelFetch(u_below, b + ivec2(1, 0), 0).r),
                    max(texelFetch(u_below, b + ivec2(0, 1), 0).r, texelFetch(u_below, b + ivec2(1, 1), 0).r));
}

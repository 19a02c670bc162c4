#version 330 core
// lines.frag for hidden lines at chosen occlusion levels: the fragment's level is the number
// of peeled depth layers (u_layer0..3, window depth, 1 where none) nearer than it by more
// than u_level_eps; fragments outside [u_level_lo, u_level_hi] are dropped.
#include "line_stroke.glsl"
uniform vec4 u_color;
uniform sampler2D u_layer0;
uniform sampler2D u_layer1;
uniform sampler2D u_layer2;
uniform sampler2D u_layer3;
uniform int u_level_lo;
uniform int u_level_hi;
uniform float u_level_eps;
in vec2 v_coord;
flat in float v_length;
out vec4 out_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float z = gl_FragCoord.z - u_level_eps;
    int level = int(texelFetch(u_layer0, p, 0).r < z) + int(texelFetch(u_layer1, p, 0).r < z)
              + int(texelFetch(u_layer2, p, 0).r < z) + int(texelFetch(u_layer3, p, 0).r < z);
    if (level < u_level_lo || level > u_level_hi) discard;
    float coverage = line_coverage(v_coord, v_length);
    if (coverage <= 0.0) discard;
    out_color = vec4(u_color.rgb, u_color.a * coverage);
}

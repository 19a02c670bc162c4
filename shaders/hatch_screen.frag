#version 330 core
// Hatching fixed to the image: band k is lines at angle a_k, spacing s_k pixels apart, i.e. the
// integers of g = (p . n_k) / s_k over the pixel position p, n_k = (-sin a_k, cos a_k).
#include "lighting.glsl"
#include "hatch.glsl"
#include "wire_texture.glsl"
uniform vec3 u_light;
in vec3 v_normal;
out vec4 out_color;

void main() {
    vec3 n = facing_normal(v_normal);
    vec4 band = u_band[hatch_band(diffuse(n, u_light))];
    float k = 0.0;
    if (band.x > 0.0) {
        vec2 p = gl_FragCoord.xy;
        float rate = 1.0 / band.x;
        k = hatch_lines(dot(p, vec2(-band.z, band.y)) * rate, rate);
        if (band.w > 0.5) {
            k = max(k, hatch_lines(dot(p, vec2(band.y, band.z)) * rate, rate));
        }
    }
    out_color = apply_wire(hatch_paint(k));
}

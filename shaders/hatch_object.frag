#version 330 core
// Hatching stuck to the model: band k is the model cut by planes of normal d_k = (cos a_k,
// sin a_k, 0), P = s_k x u_object_per_pixel apart: the integers of g = (x . d_k) / P.
// Seen larger or smaller than at the centre the cuts would crowd or thin out; as in tonal
// art maps (Praun et al. 2001) the density is kept near s_k by nested levels: with
// r = |grad g| s_k (r = 1 where the planes are s_k pixels apart on screen) and
// L = log2 r = l + f, the lines of level l + 1 (every 2^(l+1)-th plane) are drawn whole and
// those of level l in between fade out as f goes 0 -> 1: on screen they are s_k x 2^-f
// and 2 s_k x 2^-f apart, so the density changes continuously and never by more than 2x.
// Where the planes nearly touch the surface (|d . n| near 1: their cuts are rings round
// the point of tangency, a bullseye), a single-direction band turns to the planes of normal
// d rotated 90 degrees about z, which there cut the surface across (d and d' are orthogonal
// in xy, so they cannot both be tangent: 2 - (d.n)^2 - (d'.n)^2 >= 1).
#include "lighting.glsl"
#include "hatch.glsl"
#include "wire_texture.glsl"
uniform vec3 u_light;
uniform float u_object_per_pixel;
in vec3 v_normal;
in vec3 v_object;
in vec3 v_object_normal;
out vec4 out_color;

float tam_lines(vec3 dpx, vec3 dpy, vec3 d, float spacing) {
    float period = spacing * u_object_per_pixel;
    float g = dot(v_object, d) / period;
    float rate = length(vec2(dot(dpx, d), dot(dpy, d))) / period;  // |grad g|, per pixel
    float level = clamp(log2(max(rate * spacing, 1e-6)), -3.0, 12.0);  // -3: at most 8x the planes where they graze
    float l = floor(level);
    float f = level - l;
    float gl = g * exp2(-l);
    float rl = rate * exp2(-l);
    return max(hatch_lines(0.5 * gl, 0.5 * rl), (1.0 - f) * hatch_lines(gl, rl));
}

void main() {
    // derivatives in uniform control flow, before the band is picked per pixel
    vec3 dpx = dFdx(v_object);
    vec3 dpy = dFdy(v_object);
    vec3 n = facing_normal(v_normal);
    vec4 band = u_band[hatch_band(diffuse(n, u_light))];
    float k = 0.0;
    if (band.x > 0.0) {
        vec3 d = vec3(band.y, band.z, 0.0);
        vec3 across = vec3(-band.z, band.y, 0.0);
        if (band.w > 0.5) {
            k = max(tam_lines(dpx, dpy, d, band.x), tam_lines(dpx, dpy, across, band.x));
        } else {
            float c = dot(d, normalize(v_object_normal));
            float t = smoothstep(0.1, 0.3, 1.0 - c * c);  // 1: d cuts across; 0: nearly tangent
            k = t * tam_lines(dpx, dpy, d, band.x);
            if (t < 1.0) {
                // weights summing to 1 keep the mean ink through the turn
                k = min(k + (1.0 - t) * tam_lines(dpx, dpy, across, band.x), 1.0);
            }
        }
    }
    out_color = apply_wire(hatch_paint(k));
}

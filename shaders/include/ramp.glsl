// Toon ramps: 1D lookups at s = f(l.n) (tones) and s = f(h.n) (highlight).
// moderngl makes no GL_TEXTURE_1D, so a ramp is a w x 1 2D texture sampled on its centre row;
// the filtering (nearest or linear) is the texture's, set by the pass. Ramps have no mipmaps:
// textureLod at level 0 spares the rasterizer the derivative (LOD) work per pixel.
vec4 tone(sampler2D ramp, vec3 n, vec3 l) {
    return textureLod(ramp, vec2(max(dot(n, l), 0.0), 0.5), 0.0);
}

float highlight(sampler2D ramp, vec3 n, vec3 h) {
    return textureLod(ramp, vec2(max(dot(n, h), 0.0), 0.5), 0.0).r;
}

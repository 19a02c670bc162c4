// The asset's own color at a fragment (compiled in with ASSET_COLOR): material base color x
// base color texture (its UV transform applied) x vertex color, as glTF and three.js do.
// Texels are sampled as stored (sRGB values, no decoding): the render stays in the space
// the uniform colors are in. alphaMode MASK discards below the cutoff (compiled in with
// ALPHA_MASK); everything else is drawn opaque (BLEND included). The vertex color is read
// only with VERTEX_COLOR (meshes without vertex colors skip its varying). Without
// ASSET_COLOR the fill's uniform color is used.
#ifdef ASSET_COLOR
uniform vec4 u_base_color;
uniform bool u_textured;
uniform sampler2D u_base_texture;
uniform mat3 u_uv_transform;
#ifdef ALPHA_MASK
uniform float u_alpha_cutoff;
#endif
uniform bool u_unlit;
in vec2 v_uv;
#ifdef VERTEX_COLOR
in vec4 v_color;
#endif

vec4 surface_color(vec4 uniform_color) {
    vec4 c = u_base_color;
#ifdef VERTEX_COLOR
    c *= v_color;
#endif
    if (u_textured) {
        c *= texture(u_base_texture, (u_uv_transform * vec3(v_uv, 1.0)).xy);
    }
#ifdef ALPHA_MASK
    // only the programs of MASK materials discard: a shader that can discard loses the
    // early depth test, which costs the whole overdraw on llvmpipe
    if (c.a < u_alpha_cutoff) {
        discard;
    }
#endif
    return vec4(c.rgb, 1.0);
}

bool surface_unlit() {
    return u_unlit;
}
#else
vec4 surface_color(vec4 uniform_color) {
    return uniform_color;
}

bool surface_unlit() {
    return false;
}
#endif

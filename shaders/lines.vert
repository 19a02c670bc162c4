#version 330 core
// Line endpoints to clip space; lines.geom widens each segment into a screen-space quad.
// u_push moves endpoints away from the eye along their own eye ray (view-space units), so
// they land on the same pixel but deeper: the halo pass's thick lines sit behind the lines.
// u_push_px pushes at least that many pixels' width (u_pixel: view units per pixel, at unit
// distance under perspective, everywhere under orthographic), so the push scales with what a
// pixel spans at each endpoint's depth.
// in_shorten (0 or 1, default 0 when the buffer has no such attribute) marks an endpoint
// where the halo pass trims the thick line.
uniform mat4 u_view;
uniform mat4 u_proj;
uniform float u_push;
uniform float u_push_px;
uniform float u_pixel;
uniform bool u_orthographic;
in vec3 in_position;
in float in_shorten;
out float v_shorten;

void main() {
    vec4 p = u_view * vec4(in_position, 1.0);
    float push = max(u_push, u_push_px * u_pixel * (u_orthographic ? 1.0 : length(p.xyz)));
    if (push > 0.0) {
        p.xyz += u_orthographic ? vec3(0.0, 0.0, -push) : normalize(p.xyz) * push;
    }
    gl_Position = u_proj * p;
    v_shorten = in_shorten;
}

#version 330 core
// Inverted hull: each vertex moved outward along its smooth normal, in view space, by
// u_offset pixels' worth of distance at its own depth (a pixel spans 2 w / (height P[1][1])
// view units, w = -z under perspective, 1 under orthographic). On the outline the normal
// is across the view ray, so the hull shows u_offset pixels beyond it; back faces whose
// normals point away from the eye move back, behind the front faces in folds.
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec2 u_viewport;  // framebuffer pixels
uniform float u_offset;   // pixels
in vec3 in_position;
in vec3 in_normal;

void main() {
    vec4 p = u_view * vec4(in_position, 1.0);
    vec3 n = normalize(mat3(u_view) * in_normal);
    float w = u_proj[3][3] > 0.5 ? 1.0 : max(-p.z, 1e-6);  // orthographic has P[3][3] = 1
    float pixel = 2.0 * w / (u_viewport.y * u_proj[1][1]);
    gl_Position = u_proj * vec4(p.xyz + n * (u_offset * pixel), 1.0);
}

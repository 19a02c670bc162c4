// Shading normal facing the viewer, and the diffuse term.
// Back faces (open meshes, seen through holes) are lit as their visible side.
vec3 facing_normal(vec3 n) {
    n = normalize(n);
    return gl_FrontFacing ? n : -n;
}

float diffuse(vec3 n, vec3 l) {
    return max(dot(n, l), 0.0);
}

// View vector toward the eye: per fragment under perspective, constant +z under ortho.
vec3 view_vector(vec3 view_pos, bool orthographic) {
    return orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-view_pos);
}

// Sphere-map coordinate of a view-space normal n seen along the view vector v (unit, toward
// the eye). The frame is first turned so that v is +z (the minimal rotation, Rodrigues with
// k = v × z, |k| = sin, c = cos): then the map's rim, |2 st - 1| = 1, is exactly n.v = 0,
// under perspective too (indexing by n.xy alone would put the rim where n.z = 0).
vec2 sphere_map_coord(vec3 n, vec3 v) {
    vec3 k = cross(v, vec3(0.0, 0.0, 1.0));
    vec3 r = n + cross(k, n) + cross(k, cross(k, n)) / (1.0 + v.z);
    return r.xy * 0.5 + 0.5;
}

// Clips a clip-space segment against the near plane (w = z side): returns false when it is
// wholly behind the eye, else moves the endpoint behind it onto the plane.
bool clip_near(inout vec4 a, inout vec4 b) {
    float da = a.z + a.w;
    float db = b.z + b.w;
    if (da < 0.0 && db < 0.0) return false;
    if (da < 0.0) a = mix(a, b, da / (da - db));
    if (db < 0.0) b = mix(b, a, db / (db - da));
    return true;
}

#version 330 core
// Depth prepass (fill mode none, hidden-line step 1): color writes are masked by the pass.
in vec3 v_normal;
in vec3 v_view_pos;
out vec4 out_color;

void main() {
    out_color = vec4(0.0);
}

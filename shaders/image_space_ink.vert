#version 330 core
// One point per group of 2 x 2 crack words (8 x 8 pixels) of the ink's box, from
// gl_VertexID alone: group u_group0 + (id mod u_columns, id div u_columns).
// image_space_ink.geom keeps the words that have a crack within reach.
uniform ivec2 u_group0;
uniform int u_columns;
flat out ivec2 v_group;

void main() {
    v_group = u_group0 + ivec2(gl_VertexID % u_columns, gl_VertexID / u_columns);
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}

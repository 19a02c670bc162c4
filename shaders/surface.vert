#version 330 core
// Transforms mesh positions to clip space and normals to view space. The surface buffer is
// a triangle soup, so gl_VertexID % 3 is the corner: v_bary is its barycentric coordinate.
// With WIRE_EDGES each corner also takes its face's sides to ink (wire_edges.glsl).
// With SILHOUETTE_TEXTURE the smooth normal (a second buffer) feeds the folded-in ink.
// With BACK_FACE_TEST the outputs go through back_faces.geom, which passes them on as v_*.
#ifdef BACK_FACE_TEST
#define v_normal vs_normal
#define v_view_pos vs_view_pos
#define v_wire_bary vs_wire_bary
#define v_wire_sides vs_wire_sides
#define v_wire_fans vs_wire_fans
#endif
uniform mat4 u_mvp;
uniform mat4 u_view;
in vec3 in_position;
in vec3 in_normal;
out vec3 v_normal;
out vec3 v_view_pos;
out vec3 v_bary;
#ifdef ASSET_COLOR
in vec2 in_uv;
out vec2 v_uv;
#endif
#ifdef VERTEX_COLOR
in vec4 in_color;
out vec4 v_color;
#endif
#ifdef WIRE_EDGES
uniform usampler2D u_wire_sides;  // per face (gl_VertexID / 3 of the soup): its sides to ink
noperspective out vec3 v_wire_bary;
flat out uint v_wire_sides;
flat out uvec3 v_wire_fans;
#endif
#ifdef SILHOUETTE_TEXTURE
in vec3 in_smooth_normal;
centroid out vec3 v_sil_normal;
centroid out vec3 v_sil_view_pos;
#endif

void main() {
    gl_Position = u_mvp * vec4(in_position, 1.0);
    v_normal = mat3(u_view) * in_normal;
    v_view_pos = (u_view * vec4(in_position, 1.0)).xyz;
    int corner = gl_VertexID % 3;
    v_bary = vec3(corner == 0, corner == 1, corner == 2);
#ifdef WIRE_EDGES
    v_wire_bary = v_bary;
    int face = gl_VertexID / 3;
    int row = textureSize(u_wire_sides, 0).x;
    uvec4 texel = texelFetch(u_wire_sides, ivec2(face % row, face / row), 0);
    v_wire_sides = texel.r;
    v_wire_fans = texel.gba;
#endif
#ifdef ASSET_COLOR
    v_uv = in_uv;
#endif
#ifdef VERTEX_COLOR
    v_color = in_color;
#endif
#ifdef SILHOUETTE_TEXTURE
    v_sil_normal = mat3(u_view) * in_smooth_normal;
    v_sil_view_pos = v_view_pos;
#endif
}

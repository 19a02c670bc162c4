"""A mesh on the GPU: triangle soup with shading normals, and the shared line vertex buffer."""

from __future__ import annotations

import moderngl
import numpy as np

from renderer.types import Edges, Faces, Points


class GpuMesh:
    """Buffers of one mesh in one context.

    ``surface``: (3f, 6) float32 positions + corner normals, one vertex per triangle corner
    (so hard edges keep their own normals). ``points``: (n, 3) float32 positions, indexed by
    per-request edge index buffers for lines.
    """

    def __init__(
        self, ctx: moderngl.Context, vertices: Points, faces: Faces, corner_normals: np.ndarray
    ) -> None:
        self.ctx = ctx
        corners = vertices[faces].reshape(-1, 3)
        soup = np.hstack([corners, corner_normals.reshape(-1, 3)]).astype(np.float32)
        self.surface = ctx.buffer(np.ascontiguousarray(soup).tobytes())
        self.points = ctx.buffer(np.ascontiguousarray(vertices, dtype=np.float32).tobytes())
        self.face_count = len(faces)
        self.faces = faces
        self.vertices = vertices
        self.nbytes = self.surface.size + self.points.size
        self._surface_vaos: dict[int, moderngl.VertexArray] = {}

    def surface_vao(self, program: moderngl.Program) -> moderngl.VertexArray:
        """A VAO binding ``surface`` to ``program`` (cached per program)."""
        key = program.glo
        vao = self._surface_vaos.get(key)
        if vao is None:
            names = [n for n in ("in_position", "in_normal") if n in program]
            layout = "3f 3f" if len(names) == 2 else "3f 12x"
            vao = self.ctx.vertex_array(program, [(self.surface, layout, *names)])
            self._surface_vaos[key] = vao
        return vao

    def line_vao(self, program: moderngl.Program, edges: Edges) -> tuple[moderngl.VertexArray, moderngl.Buffer]:
        """A VAO drawing ``edges`` (k, 2) as GL_LINES over ``points``; release both after use."""
        index = self.ctx.buffer(np.ascontiguousarray(edges, dtype=np.int32).tobytes())
        vao = self.ctx.vertex_array(
            program, [(self.points, "3f", "in_position")], index_buffer=index, index_element_size=4
        )
        return vao, index

    def release(self) -> None:
        for vao in self._surface_vaos.values():
            vao.release()
        self.surface.release()
        self.points.release()

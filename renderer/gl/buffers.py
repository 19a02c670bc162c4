"""A mesh on the GPU: triangle soup with shading normals, and the shared line vertex buffer."""

from __future__ import annotations

from collections.abc import Callable

import moderngl
import numpy as np

from renderer.gl.appearance import GpuAppearance
from renderer.lru import LRU
from renderer.mesh import Mesh
from renderer.types import Edges, Faces, Points


class GpuMesh:
    """Buffers of one mesh in one context.

    ``surface``: (3f, 6) float32 positions + corner normals, one vertex per triangle corner
    (so hard edges keep their own normals). ``points``: (n, 3) float32 positions, indexed by
    per-request edge index buffers for lines. ``smooth_vao``: the faces indexed over
    ``points`` with smooth per-vertex normals (inverted hull, silhouette passes), made on
    first use.
    """

    def __init__(
        self, ctx: moderngl.Context, vertices: Points, faces: Faces, corner_normals: np.ndarray,
        *, look: Mesh | None = None,
    ) -> None:
        self.ctx = ctx
        self._look = look  # the mesh whose appearance (colors, UVs, materials) may be drawn
        self._appearance: GpuAppearance | None = None
        self.surface = ctx.buffer(_soup(vertices, faces, corner_normals))
        self.points = ctx.buffer(np.ascontiguousarray(vertices, dtype=np.float32).tobytes())
        self.face_count = len(faces)
        self.faces = faces
        self.vertices = vertices
        self.nbytes = self.surface.size + self.points.size
        self._surface_vaos: dict[tuple[int, int], moderngl.VertexArray] = {}
        self._smoothed: LRU[int, moderngl.Buffer] = LRU(2, on_evict=self._release_soup)
        # a slider over crease angles must not pile up index buffers: 16 edge sets at most
        self._line_cache: LRU[tuple[object, ...], tuple[moderngl.VertexArray, moderngl.Buffer]] = LRU(
            16, on_evict=_release_pair)
        self._segment_cache: LRU[tuple[object, ...], tuple[moderngl.VertexArray, moderngl.Buffer, moderngl.Buffer]] = LRU(
            4, on_evict=_release_all)
        self._smooth: tuple[moderngl.Buffer, moderngl.Buffer] | None = None
        self._corner_smooth: moderngl.Buffer | None = None
        self._smooth_vaos: dict[int, moderngl.VertexArray] = {}

    def surface_vao(self, program: moderngl.Program, surface: moderngl.Buffer | None = None) -> moderngl.VertexArray:
        """A VAO binding ``surface`` (default: the crease-split soup) to ``program`` (cached)."""
        surface = surface or self.surface
        key = (program.glo, surface.glo)
        vao = self._surface_vaos.get(key)
        if vao is None:
            names = [n for n in ("in_position", "in_normal") if n in program]
            layout = "3f 3f" if len(names) == 2 else "3f 12x"
            vao = self.ctx.vertex_array(program, [(surface, layout, *names)])
            self._surface_vaos[key] = vao
        return vao

    def surface_ink_vao(self, program: moderngl.Program, surface: moderngl.Buffer,
                        vertex_normals: np.ndarray) -> moderngl.VertexArray:
        """As :meth:`surface_vao`, with each corner's smooth, position-merged normal
        (``in_smooth_normal``; ``vertex_normals`` (n, 3) uploaded per corner on first use) for
        the fills that draw the sphere-map silhouette in their own pass (cached)."""
        if self._corner_smooth is None:
            corners = np.take(np.asarray(vertex_normals, dtype=np.float32), self.faces.ravel(), axis=0)
            self._corner_smooth = self.ctx.buffer(np.ascontiguousarray(corners))
            self.nbytes += self._corner_smooth.size
        key = (program.glo, surface.glo)
        vao = self._surface_vaos.get(key)
        if vao is None:
            names = [n for n in ("in_position", "in_normal") if n in program]
            layout = "3f 3f" if len(names) == 2 else "3f 12x"
            vao = self.ctx.vertex_array(program, [(surface, layout, *names),
                                                  (self._corner_smooth, "3f", "in_smooth_normal")])
            self._surface_vaos[key] = vao
        return vao

    def smoothed_surface(self, level: int, corner_normals: Callable[[], np.ndarray]) -> moderngl.Buffer:
        """The soup with smoothed shading normals of ``level`` (``corner_normals()`` on first use)."""
        if level <= 0:
            return self.surface

        def make() -> moderngl.Buffer:
            return self.ctx.buffer(_soup(self.vertices, self.faces, corner_normals()))

        return self._smoothed.get_or_make(level, make)

    def appearance(self) -> GpuAppearance:
        """The asset's look buffers (:mod:`renderer.gl.appearance`), made on first use."""
        if self._appearance is None:
            if self._look is None:
                raise ValueError("this GpuMesh was made without its mesh's appearance")
            self._appearance = GpuAppearance(self.ctx, self._look)
            self.nbytes += self._appearance.nbytes
        return self._appearance

    def _smooth_normals(self, vertex_normals: np.ndarray) -> tuple[moderngl.Buffer, moderngl.Buffer]:
        if self._smooth is None:
            normals = self.ctx.buffer(np.ascontiguousarray(vertex_normals, dtype=np.float32).tobytes())
            index = self.ctx.buffer(np.ascontiguousarray(self.faces, dtype=np.int32).tobytes())
            self._smooth = (normals, index)
            self.nbytes += normals.size + index.size
        return self._smooth

    def _smooth_content(self, program: moderngl.Program, normals: moderngl.Buffer) -> list[tuple[moderngl.Buffer, str, str]]:
        content = [(self.points, "3f", "in_position")]
        if "in_normal" in program:
            content.append((normals, "3f", "in_normal"))
        return content

    def smooth_vao(self, program: moderngl.Program, vertex_normals: np.ndarray) -> moderngl.VertexArray:
        """An indexed VAO of the faces over ``points`` with smooth per-vertex normals.

        ``vertex_normals``: (n, 3) float32 smooth, position-merged normals of the same mesh
        (``MeshFeatures.vertex_normals``), uploaded on first use; binds ``in_position`` and
        ``in_normal`` where ``program`` has them (cached per program).
        """
        normals, index = self._smooth_normals(vertex_normals)
        key = program.glo
        vao = self._smooth_vaos.get(key)
        if vao is None:
            vao = self.ctx.vertex_array(program, self._smooth_content(program, normals),
                                        index_buffer=index, index_element_size=4)
            self._smooth_vaos[key] = vao
        return vao

    def smooth_faces_vao(
        self, program: moderngl.Program, vertex_normals: np.ndarray, faces: Faces
    ) -> tuple[moderngl.VertexArray, moderngl.Buffer]:
        """As :meth:`smooth_vao`, drawing only ``faces`` (k, 3); release both after use."""
        normals, _ = self._smooth_normals(vertex_normals)
        index = self.ctx.buffer(np.ascontiguousarray(faces, dtype=np.int32).tobytes())
        vao = self.ctx.vertex_array(program, self._smooth_content(program, normals),
                                    index_buffer=index, index_element_size=4)
        return vao, index

    def line_vao(self, program: moderngl.Program, edges: Edges) -> tuple[moderngl.VertexArray, moderngl.Buffer]:
        """A VAO drawing ``edges`` (k, 2) as GL_LINES over ``points``; release both after use."""
        index = self.ctx.buffer(np.ascontiguousarray(edges, dtype=np.int32).tobytes())
        vao = self.ctx.vertex_array(
            program, [(self.points, "3f", "in_position")], index_buffer=index, index_element_size=4
        )
        return vao, index

    def segment_vao(self, program: moderngl.Program, points: Points,
                    edges: Edges) -> tuple[moderngl.VertexArray, moderngl.Buffer, moderngl.Buffer]:
        """A VAO drawing ``edges`` (k, 2) as GL_LINES over ``points`` (n, 3) of their own
        (curves that cross faces); release all three after use."""
        vertices = self.ctx.buffer(np.ascontiguousarray(points, dtype=np.float32).tobytes())
        index = self.ctx.buffer(np.ascontiguousarray(edges, dtype=np.int32).tobytes())
        vao = self.ctx.vertex_array(
            program, [(vertices, "3f", "in_position")], index_buffer=index, index_element_size=4
        )
        return vao, vertices, index

    def cached_segment_vao(self, program: moderngl.Program, key: tuple[object, ...], points: Points,
                           edges: Edges) -> moderngl.VertexArray:
        """Like :meth:`segment_vao` for segments that do not change with the view
        (intersection lines): built once per (program, key), kept until release."""
        return self._segment_cache.get_or_make((program.glo, *key), lambda: self.segment_vao(program, points, edges))[0]

    def cached_line_vao(self, program: moderngl.Program, key: tuple[object, ...], edges: Edges) -> moderngl.VertexArray:
        """Like :meth:`line_vao` for edge sets that do not change with the view (wireframe,
        creases at one angle, boundaries): built once per (program, key), kept until release."""
        return self._line_cache.get_or_make((program.glo, *key), lambda: self.line_vao(program, edges))[0]

    def _release_soup(self, buffer: moderngl.Buffer) -> None:
        for key in [k for k in self._surface_vaos if k[1] == buffer.glo]:
            self._surface_vaos.pop(key).release()
        buffer.release()

    def release(self) -> None:
        self._line_cache.clear()
        self._smoothed.clear()
        self._segment_cache.clear()
        if self._appearance is not None:
            self._appearance.release()
        for vao in (*self._surface_vaos.values(), *self._smooth_vaos.values()):
            vao.release()
        if self._smooth is not None:
            for buffer in self._smooth:
                buffer.release()
        if self._corner_smooth is not None:
            self._corner_smooth.release()
        self.surface.release()
        self.points.release()


def _soup(vertices: Points, faces: Faces, corner_normals: np.ndarray) -> np.ndarray:
    """(3f, 6) float32: each corner's position and shading normal, filled in place (no
    stacked float64 temporaries, no bytes copy before the upload)."""
    soup = np.empty((3 * len(faces), 6), dtype=np.float32)
    soup[:, :3] = np.take(vertices, faces.ravel(), axis=0)  # 2-3x faster than fancy indexing
    soup[:, 3:] = corner_normals.reshape(-1, 3)
    return soup


def _release_pair(pair: tuple[moderngl.VertexArray, moderngl.Buffer]) -> None:
    vao, index = pair
    vao.release()
    index.release()


def _release_all(objects: tuple[moderngl.VertexArray, moderngl.Buffer, moderngl.Buffer]) -> None:
    for obj in objects:
        obj.release()

"""A mesh on the GPU: the indexed surface with shading normals, and the shared line vertex buffer."""

from __future__ import annotations

from collections.abc import Callable

import moderngl
import numpy as np

from renderer.gl.appearance import GpuAppearance
from renderer.lru import LRU
from renderer.mesh import Mesh
from renderer.types import Edges, Faces, Points

_CORNER_BLOCK = 1 << 18  # corners per block while finding the ones a shared record cannot serve


class GpuMesh:
    """Buffers of one mesh in one context.

    ``surface``: (u, 6) float32 positions + corner normals, drawn through ``surface_index``
    (3f,) int32, one index per triangle corner in face order: corners with the same vertex
    and the same shading normal share one entry, so hard edges keep their own normals and
    llvmpipe shades each shared vertex once (a soup shades every corner). ``points``: (n, 3) float32 positions, indexed by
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
        surface, index = _indexed_soup(vertices, faces, corner_normals)
        self.surface = ctx.buffer(surface)
        self.surface_index = ctx.buffer(index)
        self._indices: dict[int, moderngl.Buffer] = {self.surface.glo: self.surface_index}
        self._soups: dict[int, moderngl.Buffer] = {}  # surface glo -> its soup (wire texture)
        self.points = ctx.buffer(np.ascontiguousarray(vertices, dtype=np.float32).tobytes())
        self.face_count = len(faces)
        self.faces = faces
        self.vertices = vertices
        self.nbytes = self.surface.size + self.surface_index.size + self.points.size
        self._surface_vaos: dict[tuple[int, int, bool], moderngl.VertexArray] = {}
        self._smoothed: LRU[int, moderngl.Buffer] = LRU(2, on_evict=self._release_soup)
        # a slider over crease angles must not pile up index buffers: 16 edge sets at most
        self._line_cache: LRU[tuple[object, ...], tuple[moderngl.VertexArray, moderngl.Buffer]] = LRU(
            16, on_evict=_release_pair)
        self._segment_cache: LRU[tuple[object, ...], tuple[moderngl.VertexArray, moderngl.Buffer, moderngl.Buffer]] = LRU(
            4, on_evict=_release_all)
        self._smooth: tuple[moderngl.Buffer, moderngl.Buffer] | None = None
        self._corner_smooth: moderngl.Buffer | None = None
        self._smooth_vaos: dict[int, moderngl.VertexArray] = {}
        self._ink_vaos: dict[tuple[int, int], moderngl.VertexArray] = {}

    def surface_vao(self, program: moderngl.Program, surface: moderngl.Buffer | None = None, *,
                    corners: bool = False) -> moderngl.VertexArray:
        """A VAO drawing ``surface`` (default: the crease-split one) with ``program`` (cached):
        indexed, triangle ``i`` from corners ``3i..3i+2``, so ``gl_PrimitiveID`` is the face.

        ``corners``: ``program`` takes the corner from ``gl_VertexID % 3`` (the 1D-texture
        wireframe's barycentrics), which only a soup gives: it draws a (3f, 6) copy of the
        surface, one vertex per corner (made on first use)."""
        surface = surface or self.surface
        key = (program.glo, surface.glo, corners)
        vao = self._surface_vaos.get(key)
        if vao is None:
            names = [n for n in ("in_position", "in_normal") if n in program]
            layout = "3f 3f" if len(names) == 2 else "3f 12x"
            if corners:
                vao = self.ctx.vertex_array(program, [(self._corner_soup(surface), layout, *names)])
            else:
                vao = self.ctx.vertex_array(program, [(surface, layout, *names)],
                                            index_buffer=self._indices[surface.glo], index_element_size=4)
            self._surface_vaos[key] = vao
        return vao

    def surface_ink_vao(self, program: moderngl.Program, surface: moderngl.Buffer,
                        vertex_normals: np.ndarray) -> moderngl.VertexArray:
        """As :meth:`surface_vao`, with each corner's smooth, position-merged normal
        (``in_smooth_normal``; ``vertex_normals`` (n, 3) uploaded per corner on first use) for
        the fills that draw the sphere-map silhouette in their own pass (cached). Drawn from
        the surface's soup (one vertex per corner), as the per-corner normals need."""
        if self._corner_smooth is None:
            corners = np.take(np.asarray(vertex_normals, dtype=np.float32), self.faces.ravel(), axis=0)
            self._corner_smooth = self.ctx.buffer(np.ascontiguousarray(corners))
            self.nbytes += self._corner_smooth.size
        key = (program.glo, surface.glo)
        vao = self._ink_vaos.get(key)
        if vao is None:
            names = [n for n in ("in_position", "in_normal") if n in program]
            layout = "3f 3f" if len(names) == 2 else "3f 12x"
            vao = self.ctx.vertex_array(program, [(self._corner_soup(surface), layout, *names),
                                                  (self._corner_smooth, "3f", "in_smooth_normal")])
            self._ink_vaos[key] = vao
        return vao

    def _corner_soup(self, surface: moderngl.Buffer) -> moderngl.Buffer:
        """The (3f, 6) soup of the indexed ``surface``, read back and expanded once."""
        soup = self._soups.get(surface.glo)
        if soup is None:
            records = np.frombuffer(surface.read(), dtype=np.float32).reshape(-1, 6)
            index = np.frombuffer(self._indices[surface.glo].read(), dtype=np.int32)
            soup = self._soups[surface.glo] = self.ctx.buffer(np.take(records, index, axis=0))
            self.nbytes += soup.size
        return soup

    def smoothed_surface(self, level: int, corner_normals: Callable[[], np.ndarray]) -> moderngl.Buffer:
        """The soup with smoothed shading normals of ``level`` (``corner_normals()`` on first use)."""
        if level <= 0:
            return self.surface

        def make() -> moderngl.Buffer:
            surface, index = _indexed_soup(self.vertices, self.faces, corner_normals())
            buffer = self.ctx.buffer(surface)
            self._indices[buffer.glo] = self.ctx.buffer(index)
            return buffer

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
        for ink in [k for k in self._ink_vaos if k[1] == buffer.glo]:
            self._ink_vaos.pop(ink).release()
        self._indices.pop(buffer.glo).release()
        soup = self._soups.pop(buffer.glo, None)
        if soup is not None:
            soup.release()
        buffer.release()

    def release(self) -> None:
        self._line_cache.clear()
        self._smoothed.clear()
        self._segment_cache.clear()
        if self._appearance is not None:
            self._appearance.release()
        for vao in (*self._surface_vaos.values(), *self._ink_vaos.values(), *self._smooth_vaos.values()):
            vao.release()
        if self._smooth is not None:
            for buffer in self._smooth:
                buffer.release()
        if self._corner_smooth is not None:
            self._corner_smooth.release()
        for soup in self._soups.values():
            soup.release()
        self.surface.release()
        self.surface_index.release()
        self.points.release()


def _indexed_soup(vertices: Points, faces: Faces, corner_normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The surface as (u, 6) float32 position + shading normal records and (3f,) int32
    indices, corner ``3i + k`` of face ``i`` at index ``3i + k``: drawn indexed, every corner
    gets the same vertex attributes as in a (3f, 6) soup, so the same pixels.

    Records ``0..n-1`` are the mesh's vertices, each with the normal of one of its corners;
    a corner whose normal has exactly those bits (every corner of a smooth vertex) indexes
    its vertex's record, any other corner (across a crease) a record of its own after them.
    """
    flat = faces.ravel()
    normals = corner_normals.reshape(-1, 3)
    reference = np.zeros(len(vertices), dtype=np.int64)
    reference[flat] = np.arange(len(flat))  # one corner of each vertex (whichever lands last)
    bits = normals.view(np.int32)
    own = np.take(bits, reference, axis=0)
    split = []
    for start in range(0, len(flat), _CORNER_BLOCK):  # blocks: small temporaries, reused
        stop = start + _CORNER_BLOCK
        block = np.take(own, flat[start:stop], axis=0) != bits[start:stop]
        split.append(start + np.flatnonzero(block[:, 0] | block[:, 1] | block[:, 2]))
    differ = np.concatenate(split) if split else np.zeros(0, dtype=np.int64)
    index = flat.astype(np.int32)
    index[differ] = len(vertices) + np.arange(len(differ), dtype=np.int32)
    surface = np.empty((len(vertices) + len(differ), 6), dtype=np.float32)
    surface[:len(vertices), :3] = vertices
    surface[:len(vertices), 3:] = np.take(normals, reference, axis=0)
    surface[len(vertices):, :3] = np.take(vertices, np.take(flat, differ), axis=0)
    surface[len(vertices):, 3:] = np.take(normals, differ, axis=0)
    return surface, index


def _release_pair(pair: tuple[moderngl.VertexArray, moderngl.Buffer]) -> None:
    vao, index = pair
    vao.release()
    index.release()


def _release_all(objects: tuple[moderngl.VertexArray, moderngl.Buffer, moderngl.Buffer]) -> None:
    for obj in objects:
        obj.release()

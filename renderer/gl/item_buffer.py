"""Item buffer: the face seen at each pixel (id + 1, 0 = background), for SVG visibility.

One R32UI colour renderbuffer with a depth-stencil texture, no multisampling (ids must not
blend), kept per size in a :class:`renderer.gl.targets.FramebufferPool`.

Back faces (:class:`BackFaces`): on llvmpipe a triangle costs its setup, binning and
coverage whether or not its fragments pass the depth test, and half a mesh's faces are back
faces, nearly all of them behind front faces. As the fill does
(:mod:`renderer.raster.passes.back_faces`), the pass draws the front faces first, then only
the back faces a max-depth grid of what the front faces left says may show
(``item_backs.geom``), or none at all where none can show (a closed, outward-wound surface
seen from outside). Each pixel then keeps the face one pass in face order keeps, but where a
front and a back face tie in depth: the first drawn wins a tie, and the front faces are now
drawn first (``tests/renderer/vector/test_item_backs.py`` checks that every changed pixel is
such a tie). Each pass is drawn in flushed runs, as the fill is, so that llvmpipe's threads
rasterise one run while the calling thread bins the next.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import moderngl
import numpy as np
from numpy.typing import NDArray

from renderer.camera import View
from renderer.gl import raw
from renderer.gl.buffers import GpuMesh
from renderer.gl.pass_cache import PassCache
from renderer.gl.shaders import ProgramRegistry, uniform, write_matrix
from renderer.gl.state import BASELINE, gl_state
from renderer.raster.passes.back_faces import bind_back_face_test, build_grid
from renderer.raster.target import PassTarget
from renderer.types import Matrix4

ItemImage = NDArray[np.uint32]  # (h, w) face id + 1 per pixel, 0 = background, row 0 the top
RUN_FACES = 1 << 14  # faces per flushed run (see _draw_runs)
MAX_RUNS = 8


@dataclass(frozen=True, eq=False)
class BackFaces:
    """How :meth:`ItemTarget.draw` draws the back faces: after the front faces, only those
    that may show (the ``item_backs`` program of ``programs``, the grid kept in ``cache``),
    or none where ``hidden`` (no back face can be the nearest: a closed, outward-wound
    surface wholly in front of the eye of ``view``)."""

    programs: ProgramRegistry
    cache: PassCache
    view: View
    hidden: bool


def _draw_runs(program: moderngl.Program, faces: int) -> None:
    """The ``faces`` triangles of the bound vertex array in face order, in runs of about
    ``RUN_FACES`` with a ``glFlush`` after each, through ctypes (without the GIL): llvmpipe
    rasterises one run while this thread bins the next (as the fill's
    :func:`renderer.raster.passes.fill.draw_in_scenes`). ``gl_PrimitiveID`` counts from 0 in
    each draw, so ``item.frag`` adds the run's first face (``u_first``, back to 0 after)."""
    first_face = uniform(program, "u_first")
    runs = max(1, min(MAX_RUNS, -(-faces // RUN_FACES)))
    step = -(-faces // runs)
    for first in range(0, faces, step):
        first_face.value = first
        raw.draw_indexed_triangles(3 * min(step, faces - first), 3 * first)
        raw.flush()
    first_face.value = 0


class ItemTarget:
    """An R32UI + depth framebuffer of ``size`` pixels."""

    def __init__(self, ctx: moderngl.Context, width: int, height: int) -> None:
        self.ctx = ctx
        self.size = (width, height)
        self._color = ctx.renderbuffer(self.size, 1, dtype="u4")
        self.fbo = ctx.framebuffer(color_attachments=[self._color])
        # a texture (D24S8, the same 24-bit depth as a depth renderbuffer), so that the
        # back-face test can build its grid from what the front faces left
        self._depth_texture = raw.create_depth_stencil_texture(*self.size)
        raw.attach_depth_stencil(self.fbo.glo, self._depth_texture)
        self._depth = ctx.external_texture(self._depth_texture, self.size, 1, 0, "f4")
        self.fbo.depth_mask = True

    def draw(self, program: moderngl.Program, gpu: GpuMesh, mvp: Matrix4,
             box: tuple[int, int, int, int] | None = None, *, backs: BackFaces | None = None) -> ItemImage:
        """Rasterise every face of ``gpu`` with ``mvp``; the nearest face wins each pixel.

        ``box`` (x, y, w, h, GL's lower-left origin): the part of the frame the mesh can
        cover; only it is read back (the readback is most of this pass), the rest is 0.
        ``backs``: the front faces first, then only the back faces that may show (None:
        every face in one pass, in face order).

        Returns
        -------
        (h, w) uint32, row 0 at the top.
        """
        # moderngl binds the program and the vertex array (drawing nothing); the draws
        # themselves go through ctypes, without the GIL: the caller's other threads work
        # while the driver shades and bins the faces
        with gl_state(self.ctx, self.fbo, BASELINE if backs is None else replace(BASELINE, cull="back")):
            self.ctx.viewport = (0, 0, *self.size)
            self.fbo.depth_mask = True
            self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            write_matrix(program, "u_mvp", mvp)
            gpu.surface_vao(program).render(moderngl.TRIANGLES, vertices=0)
            _draw_runs(program, gpu.face_count)
        if backs is not None and not backs.hidden:
            self._draw_backs(gpu, mvp, backs)
        raw.finish()  # the wait for the rasteriser, also without the GIL
        w, h = self.size
        if box is None:
            box = (0, 0, w, h)
        x, y, bw, bh = box
        out = np.zeros((h, w), dtype=np.uint32)  # C-contiguous, row 0 the top: flat indices work
        if bw > 0 and bh > 0:
            data = self.fbo.read(viewport=box, components=1, dtype="u4", alignment=1)
            out[h - y - bh : h - y, x : x + bw] = np.frombuffer(data, dtype=np.uint32).reshape(bh, bw)[::-1]
        return out

    def _draw_backs(self, gpu: GpuMesh, mvp: Matrix4, backs: BackFaces) -> None:
        """The back faces that may show past the front faces just drawn (face order, ids
        kept: ``item_backs.geom`` passes ``gl_PrimitiveIDIn`` on)."""
        t = PassTarget(self.ctx, backs.programs, backs.cache, self.fbo, self.size, 1, gpu, backs.view,
                       depth=self._depth)
        grid = build_grid(t)
        program = backs.programs["item_backs"]
        write_matrix(program, "u_mvp", mvp)
        bind_back_face_test(t, program, grid)
        with gl_state(self.ctx, self.fbo, replace(BASELINE, cull="front")):
            self.ctx.viewport = (0, 0, *self.size)
            gpu.surface_vao(program).render(moderngl.TRIANGLES, vertices=0)
            _draw_runs(program, gpu.face_count)

    def release(self) -> None:
        self.fbo.release()
        self._color.release()
        raw.delete_texture(self._depth_texture)  # the external texture does not own it

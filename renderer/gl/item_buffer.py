"""Item buffer: the face seen at each pixel (id + 1, 0 = background), for SVG visibility.

One R32UI colour renderbuffer with a depth renderbuffer, no multisampling (ids must not
blend), kept per size in a :class:`renderer.gl.targets.FramebufferPool`.
"""

from __future__ import annotations

import moderngl
import numpy as np
from numpy.typing import NDArray

from renderer.gl import raw
from renderer.gl.buffers import GpuMesh
from renderer.gl.shaders import write_matrix
from renderer.gl.state import BASELINE, gl_state
from renderer.types import Matrix4

ItemImage = NDArray[np.uint32]  # (h, w) face id + 1 per pixel, 0 = background, row 0 the top


class ItemTarget:
    """An R32UI + depth framebuffer of ``size`` pixels."""

    def __init__(self, ctx: moderngl.Context, width: int, height: int) -> None:
        self.ctx = ctx
        self.size = (width, height)
        self._color = ctx.renderbuffer(self.size, 1, dtype="u4")
        self._depth = ctx.depth_renderbuffer(self.size)
        self.fbo = ctx.framebuffer(color_attachments=[self._color], depth_attachment=self._depth)

    def draw(self, program: moderngl.Program, gpu: GpuMesh, mvp: Matrix4,
             box: tuple[int, int, int, int] | None = None) -> ItemImage:
        """Rasterise every face of ``gpu`` with ``mvp``; the nearest face wins each pixel.

        ``box`` (x, y, w, h, GL's lower-left origin): the part of the frame the mesh can
        cover; only it is read back (the readback is most of this pass), the rest is 0.

        Returns
        -------
        (h, w) uint32, row 0 at the top.
        """
        with gl_state(self.ctx, self.fbo, BASELINE):
            self.ctx.viewport = (0, 0, *self.size)
            self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            write_matrix(program, "u_mvp", mvp)
            # moderngl binds the program and the vertex array (drawing nothing); the draw
            # itself goes through ctypes, without the GIL: the caller's other threads work
            # while the driver shades and bins the faces (the same triangles, the same pixels)
            gpu.surface_vao(program).render(moderngl.TRIANGLES, vertices=0)
            raw.draw_indexed_triangles(3 * gpu.face_count)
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

    def release(self) -> None:
        self.fbo.release()
        self._color.release()
        self._depth.release()

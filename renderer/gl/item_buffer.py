"""Item buffer: the face seen at each pixel (id + 1, 0 = background), for SVG visibility.

One R32UI colour renderbuffer with a depth renderbuffer, no multisampling (ids must not
blend), kept per size in a :class:`renderer.gl.targets.FramebufferPool`.
"""

from __future__ import annotations

import moderngl
import numpy as np
from numpy.typing import NDArray

from renderer.gl.buffers import GpuMesh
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

    def draw(self, program: moderngl.Program, gpu: GpuMesh, mvp: Matrix4) -> ItemImage:
        """Rasterise every face of ``gpu`` with ``mvp``; the nearest face wins each pixel.

        Returns
        -------
        (h, w) uint32, row 0 at the top.
        """
        ctx = self.ctx
        self.fbo.use()
        ctx.viewport = (0, 0, *self.size)
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.disable(moderngl.BLEND | moderngl.CULL_FACE)
        ctx.depth_func = "<"
        ctx.polygon_offset = (0.0, 0.0)
        uniform = program["u_mvp"]
        assert isinstance(uniform, moderngl.Uniform)
        uniform.write(mvp.T.astype("f4").tobytes())
        gpu.surface_vao(program).render(moderngl.TRIANGLES)
        data = self.fbo.read(components=1, dtype="u4", alignment=1)
        w, h = self.size
        return np.frombuffer(data, dtype=np.uint32).reshape(h, w)[::-1]

    def release(self) -> None:
        self.fbo.release()
        self._color.release()
        self._depth.release()

"""Depth peeling: the first ``LAYERS`` surfaces along every pixel's ray, nearest first, as
window-depth textures and face-id images (occlusion levels of hidden lines).

Layer ``k`` is the mesh drawn again with the ``peel`` program, which drops fragments not
behind layer ``k - 1`` by more than ``PEEL_EPS``; the depth test keeps the nearest of the
rest. Pixels a layer does not reach keep depth 1 and id 0.
"""

from __future__ import annotations

import moderngl
import numpy as np
from numpy.typing import NDArray

from renderer.gl.buffers import GpuMesh
from renderer.gl.shaders import uniform, write_matrix
from renderer.gl.state import BASELINE, gl_state
from renderer.types import Matrix4

LAYERS = 4  # tells occlusion levels 0..3 apart (api_schemas.lines.MAX_LEVEL)
PEEL_EPS = 1e-6  # window depth: surfaces nearer to the previous layer than this are that layer


class DepthPeel:
    """``LAYERS`` framebuffers of ``size`` pixels: R32F window depth + R32UI face id + depth."""

    def __init__(self, ctx: moderngl.Context, width: int, height: int) -> None:
        self.ctx = ctx
        self.size = (width, height)
        self.depths = [ctx.texture(self.size, 1, dtype="f4") for _ in range(LAYERS)]
        self._ids = [ctx.renderbuffer(self.size, 1, dtype="u4") for _ in range(LAYERS)]
        self._depth = ctx.depth_renderbuffer(self.size)
        self._start = ctx.texture(self.size, 1, dtype="f4")  # "layer 0": nothing peeled yet
        self._start.write(np.full(width * height, -1.0, np.float32).tobytes())
        for tex in (*self.depths, self._start):
            tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.fbos = [ctx.framebuffer(color_attachments=[d, i], depth_attachment=self._depth)
                     for d, i in zip(self.depths, self._ids, strict=True)]

    def peel(self, program: moderngl.Program, gpu: GpuMesh, mvp: Matrix4) -> None:
        """Peel the ``LAYERS`` nearest surfaces of ``gpu`` seen with ``mvp``."""
        write_matrix(program, "u_mvp", mvp)
        uniform(program, "u_eps").value = PEEL_EPS
        uniform(program, "u_prev").value = 0
        previous = self._start
        for fbo, depth in zip(self.fbos, self.depths, strict=True):
            with gl_state(self.ctx, fbo, BASELINE):
                self.ctx.viewport = (0, 0, *self.size)
                fbo.clear(1.0, 0.0, 0.0, 0.0, depth=1.0)
                previous.use(0)
                gpu.surface_vao(program).render(moderngl.TRIANGLES)
            previous = depth

    def items(self) -> list[NDArray[np.uint32]]:
        """Per layer, (h, w) uint32 face id + 1 (0: none), row 0 the top. (A clear leaves
        integer attachments undefined, so ids count only where the layer has a depth.)"""
        w, h = self.size
        out = []
        for fbo, depth in zip(self.fbos, self.depths, strict=True):
            ids = np.frombuffer(fbo.read(components=1, dtype="u4", attachment=1, alignment=1), np.uint32)
            z = np.frombuffer(depth.read(alignment=1), np.float32)
            out.append(np.where(z < 1.0, ids, 0).astype(np.uint32).reshape(h, w)[::-1])
        return out

    def release(self) -> None:
        for fbo in self.fbos:
            fbo.release()
        for tex in (*self.depths, self._start):
            tex.release()
        for buffer in (*self._ids, self._depth):
            buffer.release()

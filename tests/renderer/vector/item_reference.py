"""The item buffer as moderngl's one draw of every face in face order: the reference the
item pass's own draws (flushed runs, ctypes without the GIL, tested back faces) must match."""

from __future__ import annotations

import moderngl
import numpy as np
from numpy.typing import NDArray

from renderer.gl.buffers import GpuMesh
from renderer.gl.item_buffer import ItemTarget
from renderer.gl.shaders import write_matrix
from renderer.gl.state import BASELINE, gl_state
from renderer.types import Matrix4


def moderngl_items(target: ItemTarget, program: moderngl.Program, gpu: GpuMesh, mvp: Matrix4) -> NDArray[np.uint32]:
    """Face id + 1 per pixel (0: background), rows top to bottom, drawn by moderngl."""
    width, height = target.fbo.size
    with gl_state(target.ctx, target.fbo, BASELINE):
        target.ctx.viewport = (0, 0, width, height)
        target.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        write_matrix(program, "u_mvp", mvp)
        gpu.surface_vao(program).render(moderngl.TRIANGLES)
    data = target.fbo.read(components=1, dtype="u4", alignment=1)
    return np.frombuffer(data, dtype=np.uint32).reshape(height, width)[::-1]

"""Styled strokes in the PNG: the triangles of the vector drawing's stroke outlines
(:mod:`renderer.vector.strokes`), blended over the frame last, with no depth test (their
visibility was decided by the drawing)."""

from __future__ import annotations

from collections.abc import Sequence

import moderngl
import numpy as np
from numpy.typing import NDArray

from renderer.gl.shaders import uniform
from renderer.gl.state import GLState
from renderer.raster.target import PassTarget
from renderer.style import RGBA


def draw_strokes(t: PassTarget, strokes: Sequence[tuple[NDArray[np.float64], RGBA]]) -> None:
    """Each (triangles (k, 3, 2) in output pixels, color) of ``strokes``, scaled to the target."""
    program = t.programs["stroke"]
    uniform(program, "u_viewport").value = (float(t.size[0]), float(t.size[1]))
    with t.state(GLState(depth_test=False, depth_write=False, blend=True)):
        for triangles, color in strokes:
            if len(triangles) == 0:
                continue
            data = np.ascontiguousarray(triangles.reshape(-1, 2) * t.scale, dtype=np.float32)
            buffer = t.ctx.buffer(data.tobytes())
            vao = t.ctx.vertex_array(program, [(buffer, "2f", "in_position")])
            uniform(program, "u_color").value = color
            vao.render(moderngl.TRIANGLES)
            vao.release()
            buffer.release()

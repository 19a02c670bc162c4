"""Wireframe by stencil (the lecture's exact method): for each polygon, its outline marks
the stencil, then its fill is drawn where the stencil is not marked.

The lecture restores the stencil after every polygon. Here each polygon marks with its own
reference value (1..255) instead, so a mark left by an earlier polygon never blocks a later
one; the stencil is cleared once every 255 polygons. The image is the same as with the
per-polygon restore, with one draw call fewer per polygon. The work is per polygon by
nature, so the renderer caps the face count for this method (``LimitExceeded``).
"""

from __future__ import annotations

import moderngl
import numpy as np

from api_schemas.fill import Fill, NoFill
from api_schemas.lines import Offset
from renderer.camera import View
from renderer.gl import raw
from renderer.gl.buffers import GpuMesh
from renderer.gl.targets import set_write_masks
from renderer.raster.passes.fill import FillContext, fill_program, set_fill_uniforms
from renderer.raster.passes.lines import LineStroke, LineTarget, blend_over, set_line_uniforms
from renderer.gl.shaders import uniform

_REFS = 255


def draw_stencil_wireframe(
    fc: FillContext, gpu: GpuMesh, view: View, fill: Fill, light: np.ndarray, offset: Offset,
    lt: LineTarget, stroke: LineStroke,
) -> None:
    ctx = fc.ctx
    surface = fill_program(fc, fill)
    release = set_fill_uniforms(ctx, surface, view, fill, light)
    surface_vao = gpu.surface_vao(surface)
    lines = lt.program
    set_line_uniforms(lt, stroke)
    uniform(lines, "u_hard").value = True  # outlines mark whole pixels: no half-covered fringe
    # Non-indexed (f * 6 endpoints): draw i is then exactly vertices 6i..6i+5.
    outline = ctx.buffer(np.ascontiguousarray(gpu.vertices[gpu.faces[:, [0, 1, 1, 2, 2, 0]]], dtype=np.float32).tobytes())
    outline_vao = ctx.vertex_array(lines, [(outline, "3f", "in_position")])
    color_fill = not isinstance(fill, NoFill)
    ctx.enable(moderngl.DEPTH_TEST)
    blend_over(ctx)
    fc.fbo.depth_mask = True
    raw.stencil_test(True)
    raw.clear_stencil(0)
    for i in range(gpu.face_count):
        ref = i % _REFS + 1
        if ref == 1 and i:
            raw.clear_stencil(0)
        # 1. Outline: color and depth where it passes the depth test; stencil := ref there.
        raw.stencil_func(raw.GL_ALWAYS, ref, 0xFF)
        raw.stencil_op(raw.GL_KEEP, raw.GL_KEEP, raw.GL_REPLACE)
        ctx.depth_func = "<="
        ctx.polygon_offset = (0.0, 0.0)
        outline_vao.render(moderngl.LINES, vertices=6, first=6 * i)
        # 2. Fill where the outline did not mark.
        raw.stencil_func(raw.GL_NOTEQUAL, ref, 0xFF)
        raw.stencil_op(raw.GL_KEEP, raw.GL_KEEP, raw.GL_KEEP)
        ctx.depth_func = "<"
        ctx.polygon_offset = (offset.factor, offset.units)
        if not color_fill:
            set_write_masks(fc.fbo, color=False, depth=True)
        surface_vao.render(moderngl.TRIANGLES, vertices=3, first=3 * i)
        if not color_fill:
            set_write_masks(fc.fbo, color=True, depth=True)
    raw.stencil_test(False)
    ctx.polygon_offset = (0.0, 0.0)
    outline_vao.release()
    outline.release()
    for obj in release:
        obj.release()

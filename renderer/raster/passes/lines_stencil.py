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

from api_schemas.fill import NoFill
from renderer.assets.materials import Material
from renderer.gl import raw
from renderer.gl.state import GLState
from renderer.plan import Ink, SurfacePlan
from renderer.prepared import PreparedMesh
from renderer.raster.passes.fill import fill_program, set_fill_uniforms, surface_buffer
from renderer.raster.passes.lines import LineStroke, set_line_uniforms
from renderer.raster.target import PassTarget

_REFS = 255


def draw_stencil_wireframe(t: PassTarget, prepared: PreparedMesh, surface: SurfacePlan, light: np.ndarray,
                           wire: Ink) -> None:
    """The surface and its visible wireframe (``wire``), one polygon at a time.

    Within the pass's own state (stencil test, blending, depth writes) each polygon switches
    depth function, polygon offset and, for fill ``none``, the color mask: the per-polygon
    toggles are the method, so they are set directly; the baseline returns after the pass.
    """
    ctx, fbo, gpu = t.ctx, t.fbo, t.gpu
    fill = surface.fill
    offset = (surface.offset.factor, surface.offset.units)
    # one program for every face: the discarding one when some material is MASK
    mask = surface.asset and gpu.appearance().masked
    vertex_color = surface.asset and gpu.appearance().vertex_colors
    program = fill_program(t.programs, fill, asset=surface.asset, vertex_color=vertex_color, mask=mask,
                           hatch=surface.hatch)
    release = set_fill_uniforms(ctx, program, t.view, fill, light, asset=surface.asset, hatch=surface.hatch)
    # with asset colors the faces go material by material (the look's sorted soup), each
    # material's uniforms bound where its range starts
    order = np.arange(gpu.face_count)
    starts: dict[int, Material] = {}
    if surface.asset:
        look = gpu.appearance()
        order = look.order
        surface_vao = look.vao(program, surface.smoothing, lambda: prepared.shading_normals(surface.smoothing))
        starts = {r.first // 3: r.material for r in look.ranges}
    else:
        surface_vao = gpu.surface_vao(program, surface_buffer(t, prepared, surface))
    # Outlines mark whole pixels: no half-covered fringe.
    lines = set_line_uniforms(t, LineStroke(wire.width, wire.rgba, hard=True))
    # Non-indexed (f * 6 endpoints): draw i is then exactly vertices 6i..6i+5.
    outline = ctx.buffer(np.ascontiguousarray(gpu.vertices[gpu.faces[order][:, [0, 1, 1, 2, 2, 0]]],
                                              dtype=np.float32).tobytes())
    outline_vao = ctx.vertex_array(lines, [(outline, "3f", "in_position")])
    color_fill = not isinstance(fill, NoFill)
    with t.state(GLState(blend=True, stencil_test=True)):
        raw.clear_stencil(0)
        for i in range(gpu.face_count):
            if i in starts:
                look.bind(program, starts[i])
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
            ctx.polygon_offset = offset
            if not color_fill:
                set_color_writes(fbo, False)
            surface_vao.render(moderngl.TRIANGLES, vertices=3, first=3 * i)
            if not color_fill:
                set_color_writes(fbo, True)
    outline_vao.release()
    outline.release()
    for obj in release:
        obj.release()


def set_color_writes(fbo: moderngl.Framebuffer, on: bool) -> None:
    """moderngl applies a color mask when the framebuffer is bound: set it, re-bind."""
    fbo.color_mask = (on, on, on, on)
    fbo.use()

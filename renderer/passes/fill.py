"""Surface fill pass: none (depth only), flat, lambert, toon, gooch."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from api_schemas.fill import Fill, FlatFill, GoochFill, LambertFill, NoFill, ToonFill
from api_schemas.lines import Offset
from renderer.camera import View
from renderer.gl.buffers import GpuMesh
from renderer.gl.shaders import ProgramRegistry
from renderer.passes.toon import bind_toon
from renderer.style import rgba


@dataclass(frozen=True)
class FillContext:
    ctx: moderngl.Context
    programs: ProgramRegistry
    fbo: moderngl.Framebuffer


def draw_fill(
    fc: FillContext, gpu: GpuMesh, view: View, fill: Fill, light: np.ndarray, offset: Offset
) -> None:
    """Fill the surface and write depth, pushed back by ``offset`` (glPolygonOffset)."""
    ctx = fc.ctx
    name = {NoFill: "fill_depth", FlatFill: "fill_flat", LambertFill: "fill_lambert",
            ToonFill: "fill_toon", GoochFill: "fill_gooch"}[type(fill)]
    program = fc.programs[name]
    program["u_mvp"].write(view.mvp.T.astype("f4").tobytes())
    if "u_view" in program:
        program["u_view"].write(view.view.T.astype("f4").tobytes())
    if "u_light" in program:
        program["u_light"].value = tuple(float(x) for x in light)
    release = []
    if isinstance(fill, (FlatFill, LambertFill)):
        program["u_color"].value = rgba(fill.color)
        if isinstance(fill, LambertFill):
            program["u_ambient"].value = fill.ambient
    elif isinstance(fill, GoochFill):
        base = np.array(rgba(fill.color)[:3])
        program["u_cool"].value = tuple(np.clip(np.array(rgba(fill.cool)[:3]) + fill.alpha * base, 0, 1))
        program["u_warm"].value = tuple(np.clip(np.array(rgba(fill.warm)[:3]) + fill.beta * base, 0, 1))
        program["u_alpha"].value = rgba(fill.color)[3]
    elif isinstance(fill, ToonFill):
        release = bind_toon(ctx, program, fill, view.orthographic)
    ctx.enable(moderngl.DEPTH_TEST)
    ctx.disable(moderngl.BLEND)
    ctx.depth_func = "<"
    ctx.polygon_offset = (offset.factor, offset.units)
    if isinstance(fill, NoFill):
        fc.fbo.color_mask = (False, False, False, False)
    gpu.surface_vao(program).render(moderngl.TRIANGLES)
    fc.fbo.color_mask = (True, True, True, True)
    ctx.polygon_offset = (0.0, 0.0)
    for obj in release:
        obj.release()

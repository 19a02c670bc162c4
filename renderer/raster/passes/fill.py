"""Surface fill pass: none (depth only), flat, lambert, toon, gooch."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from api_schemas.fill import Fill, FlatFill, GoochFill, LambertFill, NoFill, ToonFill
from api_schemas.lines import Offset, Wireframe
from renderer.camera import View
from renderer.gl.buffers import GpuMesh
from renderer.gl.pass_cache import PassCache
from renderer.gl.shaders import ProgramRegistry, uniform
from renderer.gl.targets import set_write_masks
from renderer.raster.passes.lines import blend_over
from renderer.raster.passes.lines_texture import bind_wire_texture
from renderer.raster.passes.toon import bind_toon
from renderer.style import rgba


@dataclass(frozen=True)
class FillContext:
    ctx: moderngl.Context
    programs: ProgramRegistry
    fbo: moderngl.Framebuffer
    size: tuple[int, int]  # framebuffer pixels
    scale: int  # supersampling factor: output pixels -> framebuffer pixels
    cache: PassCache  # GL objects kept between frames of this context


_PROGRAM = {NoFill: "fill_depth", FlatFill: "fill_flat", LambertFill: "fill_lambert",
            ToonFill: "fill_toon", GoochFill: "fill_gooch"}


def fill_program(fc: FillContext, fill: Fill, *, wire: bool = False) -> moderngl.Program:
    return fc.programs[_PROGRAM[type(fill)] + ("_wire" if wire else "")]


def draw_fill(
    fc: FillContext, gpu: GpuMesh, view: View, fill: Fill, light: np.ndarray, offset: Offset,
    texture_wire: Wireframe | None = None,
) -> None:
    """Fill the surface and write depth (unless the framebuffer's depth mask is off), pushed
    back by ``offset`` (glPolygonOffset). ``texture_wire``: the 1D-texture wireframe, drawn
    in the same pass."""
    ctx = fc.ctx
    program = fill_program(fc, fill, wire=texture_wire is not None)
    release = set_fill_uniforms(ctx, program, view, fill, light)
    if texture_wire is not None:
        release += bind_wire_texture(ctx, program, texture_wire, fc.scale)
    ctx.enable(moderngl.DEPTH_TEST)
    ctx.depth_func = "<"
    ctx.polygon_offset = (offset.factor, offset.units)
    depth_writes = fc.fbo.depth_mask
    if isinstance(fill, NoFill) and texture_wire is None:
        set_write_masks(fc.fbo, color=False, depth=depth_writes)
    if isinstance(fill, NoFill) and texture_wire is not None:
        blend_over(ctx)
    else:
        ctx.disable(moderngl.BLEND)
    gpu.surface_vao(program).render(moderngl.TRIANGLES)
    set_write_masks(fc.fbo, color=True, depth=depth_writes)
    ctx.polygon_offset = (0.0, 0.0)
    for obj in release:
        obj.release()


def set_fill_uniforms(
    ctx: moderngl.Context, program: moderngl.Program, view: View, fill: Fill, light: np.ndarray
) -> list[moderngl.Texture]:
    """Uniforms of the fill program; returns textures to release after drawing."""
    uniform(program, "u_mvp").write(view.mvp.T.astype("f4").tobytes())
    if "u_view" in program:
        uniform(program, "u_view").write(view.view.T.astype("f4").tobytes())
    if "u_light" in program:
        uniform(program, "u_light").value = tuple(float(x) for x in light)
    release: list[moderngl.Texture] = []
    if isinstance(fill, (FlatFill, LambertFill)):
        uniform(program, "u_color").value = rgba(fill.color)
        if isinstance(fill, LambertFill):
            uniform(program, "u_ambient").value = fill.ambient
    elif isinstance(fill, GoochFill):
        base = np.array(rgba(fill.color)[:3])
        uniform(program, "u_cool").value = tuple(np.clip(np.array(rgba(fill.cool)[:3]) + fill.alpha * base, 0, 1))
        uniform(program, "u_warm").value = tuple(np.clip(np.array(rgba(fill.warm)[:3]) + fill.beta * base, 0, 1))
        uniform(program, "u_alpha").value = rgba(fill.color)[3]
    elif isinstance(fill, ToonFill):
        release = bind_toon(ctx, program, fill, view.orthographic)
    return release

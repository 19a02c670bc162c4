"""Edge lines as screen-space quads (lines.geom): any width, round caps, antialiased edges,
optional dashes; the one routine every edge-based line pass draws with."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl

from renderer.camera import View
from renderer.gl.buffers import GpuMesh
from renderer.style import RGBA
from renderer.types import Edges
from renderer.gl.shaders import uniform

# Lines are pulled toward the viewer by this much NDC depth on top of the fill's polygon
# offset, so a wide quad spilling over the faces beside a crease is not cut by them.
DEPTH_BIAS = 2e-5


@dataclass(frozen=True)
class LineStroke:
    width: float  # pixels of the framebuffer (already × supersampling)
    color: RGBA
    dash: float = 0.0  # dash length in pixels, 0 = solid
    shorten: float = 0.0  # pixels trimmed off both ends (halo depth pass)
    depth_bias: float = DEPTH_BIAS  # NDC depth toward the viewer
    push: float = 0.0  # view-space distance moved away from the eye along each eye ray


@dataclass(frozen=True)
class LineTarget:
    ctx: moderngl.Context
    program: moderngl.Program
    gpu: GpuMesh
    view: View
    size: tuple[int, int]  # framebuffer pixels


def set_line_uniforms(lt: LineTarget, stroke: LineStroke) -> None:
    program = lt.program
    uniform(program, "u_view").write(lt.view.view.T.astype("f4").tobytes())
    uniform(program, "u_proj").write(lt.view.proj.T.astype("f4").tobytes())
    uniform(program, "u_orthographic").value = lt.view.orthographic
    uniform(program, "u_push").value = stroke.push
    uniform(program, "u_viewport").value = (float(lt.size[0]), float(lt.size[1]))
    uniform(program, "u_width").value = stroke.width
    uniform(program, "u_color").value = stroke.color
    uniform(program, "u_dash").value = stroke.dash
    uniform(program, "u_shorten").value = stroke.shorten
    uniform(program, "u_hard").value = False
    uniform(program, "u_depth_bias").value = stroke.depth_bias


def blend_over(ctx: moderngl.Context) -> None:
    """RGB over, alpha accumulates: a transparent background ends up premultiplied."""
    ctx.enable(moderngl.BLEND)
    # Separate alpha factors (glBlendFuncSeparate); moderngl's stub types only the pair form.
    ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA,  # type: ignore[assignment]
                      moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA)


def draw_edges(lt: LineTarget, edges: Edges, stroke: LineStroke, *, depth_func: str = "<=",
               cache_key: tuple[object, ...] | None = None) -> None:
    """Draw ``edges`` (k, 2) over the mesh, depth-tested with ``depth_func``, blended.

    ``cache_key`` names an edge set that does not change with the view, so its GPU index
    buffer is kept with the mesh. Depth and color write masks are the framebuffer's, set by
    the calling pass.
    """
    if len(edges) == 0:
        return
    ctx = lt.ctx
    set_line_uniforms(lt, stroke)
    ctx.enable(moderngl.DEPTH_TEST)
    blend_over(ctx)
    ctx.depth_func = depth_func
    if cache_key is not None:
        lt.gpu.cached_line_vao(lt.program, cache_key, edges).render(moderngl.LINES)
        return
    vao, index = lt.gpu.line_vao(lt.program, edges)
    vao.render(moderngl.LINES)
    vao.release()
    index.release()

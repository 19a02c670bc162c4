"""Edge lines as screen-space quads (lines.geom): any width, round caps, antialiased edges."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl

from renderer.camera import View
from renderer.gl.buffers import GpuMesh
from renderer.style import RGBA
from renderer.types import Edges

# Lines are pulled toward the viewer by this much NDC depth on top of the fill's polygon
# offset, so a wide quad spilling over the faces beside a crease is not cut by them.
_DEPTH_BIAS = 2e-5


@dataclass(frozen=True)
class LineStroke:
    width: float  # pixels of the framebuffer (already × supersampling)
    color: RGBA


def draw_edges(
    ctx: moderngl.Context,
    program: moderngl.Program,
    gpu: GpuMesh,
    view: View,
    size: tuple[int, int],
    edges: Edges,
    stroke: LineStroke,
    *,
    depth_func: str = "<=",
) -> None:
    """Draw ``edges`` (k, 2) over the mesh, depth-tested with ``depth_func``, blended."""
    if len(edges) == 0:
        return
    program["u_mvp"].write(view.mvp.T.astype("f4").tobytes())
    program["u_viewport"].value = (float(size[0]), float(size[1]))
    program["u_width"].value = stroke.width
    program["u_color"].value = stroke.color
    program["u_depth_bias"].value = _DEPTH_BIAS
    ctx.enable(moderngl.DEPTH_TEST | moderngl.BLEND)
    ctx.depth_func = depth_func
    # RGB over, alpha accumulates: a transparent background ends up premultiplied.
    ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA,
                      moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA)
    vao, index = gpu.line_vao(program, edges)
    vao.render(moderngl.LINES)
    vao.release()
    index.release()

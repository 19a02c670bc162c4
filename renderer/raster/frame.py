"""One frame: the passes a request asks for, in order, into a render target.

1. Surface: the fill with polygon offset, writing depth (hidden-line step 1; with fill
   ``none`` color writes are off). ``hidden.mode = show`` writes no depth at all. The
   ``stencil`` and ``texture`` wireframe methods replace this pass with their own.
2. Silhouettes that are passes rather than edges (texture, back faces, image space).
3. Halo depth (when ``halo.width > 0``): thick lines into the z-buffer only.
4. Hidden lines (``dashed``/``faint``): every line set with the complementary depth test.
5. Visible lines, depth-tested: wireframe, creases, boundaries, object-space silhouettes.
"""

from __future__ import annotations

from dataclasses import dataclass

import moderngl

from api_schemas.fill import NoFill
from api_schemas.lines import LineStyle, Offset
from api_schemas.request import RenderRequest
from renderer.camera import View, light_direction
from renderer.gl.buffers import GpuMesh
from renderer.gl.pass_cache import PassCache
from renderer.gl.shaders import ProgramRegistry
from renderer.gl.targets import RenderTarget
from renderer.linesets import LineSet, line_sets
from renderer.raster.passes.fill import FillContext, draw_fill
from renderer.raster.passes.halo import draw_halo_depth
from renderer.raster.passes.hidden_line import draw_hidden
from renderer.raster.passes.lines import LineStroke, LineTarget, draw_edges
from renderer.raster.passes.lines_stencil import draw_stencil_wireframe
from renderer.raster.passes.silhouette import draw_silhouette_pass
from renderer.prepared import PreparedMesh
from renderer.style import background_rgba, rgba


@dataclass(frozen=True)
class FrameInputs:
    ctx: moderngl.Context
    programs: ProgramRegistry
    prepared: PreparedMesh
    gpu: GpuMesh
    request: RenderRequest
    view: View
    cache: PassCache


def _stroke(style: LineStyle, scale: int) -> LineStroke:
    return LineStroke(width=style.width * scale, color=rgba(style.color))


def _drawn_by_lines(s: LineSet, request: RenderRequest) -> bool:
    """Visible wireframe edges are the surface pass's own with the stencil/texture methods."""
    method = request.lines.wireframe.method
    return not (s.kind == "wireframe" and method != "polygon_offset"
                and request.lines.hidden.mode != "show")


def fill_offset(offset: Offset, sets: list[LineSet], scale: int) -> Offset:
    """The fill's polygon offset: ``factor`` counts per pixel of line reach.

    glPolygonOffset pushes a polygon back by factor × its depth slope per pixel. A line quad
    has the depth of its centre line across its whole width, so over a facet sloping toward
    the viewer it is hidden unless the fill is pushed back by the slope times the quad's
    half width (+1 px feather): the factor is scaled by that reach, for the widest line.
    """
    reach = max((s.style.width * scale / 2 + 1 for s in sets), default=1.0)
    # a GL value, no longer a request field: it may pass the request's bound (factor <= 16)
    return offset.model_copy(update={"factor": offset.factor * reach})


def draw_frame(inputs: FrameInputs, target: RenderTarget) -> None:
    request, ctx, view = inputs.request, inputs.ctx, inputs.view
    lines = request.lines
    scale = target.sampling.scale
    show_all = lines.hidden.mode == "show"
    target.use()
    target.clear(background_rgba(request.output.background))
    fc = FillContext(ctx, inputs.programs, target.fbo, target.size, scale, inputs.cache)
    light = light_direction(request.light, view)
    sets = line_sets(inputs.prepared, request, view)
    lt = LineTarget(ctx, inputs.programs["lines"], inputs.gpu, view, target.size)
    offset = fill_offset(lines.offset, sets, scale)

    # 1. Surface.
    wire = lines.wireframe
    if wire.enabled and wire.method == "stencil" and not show_all:
        draw_stencil_wireframe(fc, inputs.gpu, view, request.fill, light, offset, lt,
                               _stroke(wire, scale))
    elif not (show_all and isinstance(request.fill, NoFill)):
        texture_wire = wire if wire.enabled and wire.method == "texture" and not show_all else None
        target.fbo.depth_mask = not show_all
        draw_fill(fc, inputs.gpu, view, request.fill, light, offset, texture_wire)

    # 2. Silhouette passes.
    if lines.silhouette.enabled:
        draw_silhouette_pass(fc, inputs.prepared, inputs.gpu, view, lines.silhouette, lines.offset)

    # 3. Halo depth.
    target.fbo.depth_mask = False
    if lines.halo.width > 0:
        draw_halo_depth(lt, target.fbo, inputs.prepared.mesh.vertices,
                        [(s.edges, s.style.width * scale) for s in sets], lines.halo, lines.offset, scale,
                        inputs.prepared.radius)

    # 4. Hidden lines.
    if lines.hidden.mode in ("dashed", "faint"):
        draw_hidden(lt, sets, lines.hidden, scale)

    # 5. Visible lines.
    for s in sets:
        if _drawn_by_lines(s, request):
            draw_edges(lt, s.edges, _stroke(s.style, scale), cache_key=s.cache_key)
    target.fbo.depth_mask = True

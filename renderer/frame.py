"""One frame: the passes a request asks for, in order, into a render target."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl

from api_schemas.lines import LineStyle, ObjectSpace
from api_schemas.request import RenderRequest
from renderer.camera import View, light_direction
from renderer.features import crease_edges
from renderer.gl.buffers import GpuMesh
from renderer.gl.shaders import ProgramRegistry
from renderer.gl.targets import RenderTarget
from renderer.passes.fill import FillContext, draw_fill
from renderer.passes.lines import LineStroke, draw_edges
from renderer.prepared import PreparedMesh
from renderer.silhouettes import silhouette_edges
from renderer.style import background_rgba, rgba
from renderer.types import Edges


@dataclass(frozen=True)
class FrameInputs:
    ctx: moderngl.Context
    programs: ProgramRegistry
    prepared: PreparedMesh
    gpu: GpuMesh
    request: RenderRequest
    view: View


def _stroke(style: LineStyle, scale: int) -> LineStroke:
    return LineStroke(width=style.width * scale, color=rgba(style.color))


def line_sets(prepared: PreparedMesh, request: RenderRequest, view: View) -> list[tuple[LineStyle, Edges]]:
    """The enabled line types with their edges, in drawing order (silhouettes on top)."""
    lines = request.lines
    features = prepared.features
    out: list[tuple[LineStyle, Edges]] = []
    if lines.crease.enabled:
        out.append((lines.crease, crease_edges(features, lines.crease.angle)))
    if lines.boundary.enabled:
        out.append((lines.boundary, features.boundary_edges))
    silhouette = lines.silhouette
    if silhouette.enabled and isinstance(silhouette, ObjectSpace):
        out.append((silhouette, silhouette_edges(features, prepared.centroids, view)))
    return out


def draw_frame(inputs: FrameInputs, target: RenderTarget) -> None:
    request = inputs.request
    scale = target.sampling.scale
    target.use()
    target.clear(background_rgba(request.output.background))
    fc = FillContext(inputs.ctx, inputs.programs, target.fbo)
    light = light_direction(request.light, inputs.view)
    draw_fill(fc, inputs.gpu, inputs.view, request.fill, light, request.lines.offset)
    target.fbo.depth_mask = False
    for style, edges in line_sets(inputs.prepared, request, inputs.view):
        draw_edges(inputs.ctx, inputs.programs["lines"], inputs.gpu, inputs.view, target.size,
                   edges, _stroke(style, scale))
    target.fbo.depth_mask = True

"""The vector drawing of one request: line sets -> visible/hidden runs -> chained, simplified
polylines in layers, with halos and the fill layer, ready for :func:`renderer.vector.svg.write_svg`.

Silhouettes in SVG are always the object-space edges for the request's camera, whatever the
raster ``method`` (texture, back-face and image-space silhouettes are raster techniques);
their width and colour are the request's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from api_schemas.lines import ObjectSpace
from api_schemas.request import RenderRequest
from renderer.camera import View
from renderer.linesets import LineSet, line_sets
from renderer.vector.polylines import Polylines, chain_runs, simplify, trim
from renderer.prepared import PreparedMesh
from renderer.vector.svg import Drawing, Halo, LineLayer, Stroke
from renderer.vector.fill import Region
from renderer.vector.visibility import Screen, all_visible, edge_faces_of, edge_runs

SIMPLIFY_TOLERANCE = 0.1  # output pixels
SNAP = 0.75  # output pixels: free ends of runs this close are joined (see polylines.snap_ends)
MAX_VISIBILITY_SIDE = 8192  # item buffer pixels per side
HALO_COLOR_ON_TRANSPARENT = "#ffffff"


def visibility_scale(width: int, height: int) -> int:
    """Item-buffer pixels per output pixel: 2 (a buffer pixel is half an output pixel, so
    run ends are placed within a quarter pixel) unless that would pass ``MAX_VISIBILITY_SIDE``."""
    return 2 if 2 * max(width, height) <= MAX_VISIBILITY_SIDE else 1


def svg_line_sets(prepared: PreparedMesh, request: RenderRequest, view: View) -> list[LineSet]:
    lines = request.lines
    sil = lines.silhouette
    if sil.enabled and not isinstance(sil, ObjectSpace):
        edges_sil = ObjectSpace(width=sil.width, color=sil.color)
        request = request.model_copy(
            update={"lines": lines.model_copy(update={"silhouette": edges_sil})})
    return line_sets(prepared, request, view)


@dataclass(frozen=True)
class Fill:
    raster: bytes | None = None
    vector: list[Region] | None = None


def build_drawing(
    prepared: PreparedMesh, request: RenderRequest, view: View,
    items: NDArray[np.uint32] | None, scale: int, metadata: str, fill: Fill,
) -> Drawing:
    """``items``: the item buffer at ``scale`` × the output size (``None`` when
    ``hidden.mode = show``: nothing is removed)."""
    lines = request.lines
    features = prepared.features
    screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, view)
    hidden_mode = lines.hidden.mode
    layers: list[LineLayer] = []
    hidden: list[Polylines] = []
    for s in svg_line_sets(prepared, request, view):
        if items is None:
            runs = all_visible(screen, s.edges)
        else:
            faces = edge_faces_of(s.edges, features.edges, features.edge_faces)
            runs = edge_runs(screen, s.edges, faces, items, scale)
        seen = chain_runs(runs.select(True), s.edges, screen.points, snap=SNAP)
        seen = simplify(seen, SIMPLIFY_TOLERANCE)
        layers.append(LineLayer(s.kind, Stroke(s.style.color, s.style.width), seen))
        if hidden_mode in ("dashed", "faint"):
            behind = chain_runs(runs.select(False), s.edges, screen.points, snap=SNAP)
            hidden.append(simplify(behind, SIMPLIFY_TOLERANCE))
    if lines.halo.width > 0:
        background = request.output.background
        color = HALO_COLOR_ON_TRANSPARENT if background == "transparent" else background
        layers = [with_halo(layer, lines.halo.width, lines.halo.shorten, color) for layer in layers]
    if hidden:
        h = lines.hidden
        stroke = Stroke(h.color, h.width, h.dash if hidden_mode == "dashed" else 0.0)
        layers.insert(0, LineLayer("hidden", stroke, Polylines.concat(hidden)))
    out = request.output
    return Drawing(
        width=out.width, height=out.height,
        title=f"inkmesh render {out.width}x{out.height}",
        metadata=metadata,
        background=None if out.background == "transparent" else out.background,
        layers=layers, raster_fill=fill.raster, vector_fill=fill.vector,
    )


def with_halo(layer: LineLayer, width: float, shorten: bool, color: str) -> LineLayer:
    """Lines sorted far to near (mean NDC depth), each under a ``2 × width`` wider stroke of
    ``color``, shortened by ``width`` at open ends when ``shorten``."""
    order = np.argsort(-layer.lines.mean_depth(), kind="stable")
    lines = layer.lines.take(order)
    halo_lines, of_line = trim(lines, width if shorten else 0.0)
    halo = Halo(halo_lines, of_line, Stroke(color, layer.stroke.width + 2 * width))
    return LineLayer(layer.name, layer.stroke, lines, halo)

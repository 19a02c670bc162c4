"""The vector drawing of one request: line sets -> visible/hidden runs -> chained, simplified
polylines in layers, with halos and the fill layer, ready for :func:`renderer.vector.svg.write_svg`.

The plan is :func:`renderer.plan.plan_frame`'s with ``vector=True``: its silhouettes are the
object-space edges whatever the raster ``method``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from renderer.plan import DEEPEST, FramePlan, HaloPlan
from renderer.prepared import PreparedMesh
from renderer.style import RGBA
from renderer.vector.fill import Region
from renderer.vector.polylines import Polylines, chain_runs, simplify, trim
from renderer.vector.strokes import style_strokes
from renderer.vector.svg import Drawing, Halo, LineLayer, Stroke, Styled
from renderer.vector.visibility import Runs, Screen, all_visible, edge_faces_of, edge_runs, occlusion_levels

Floats = NDArray[np.float64]
SIMPLIFY_TOLERANCE = 0.1  # output pixels
SNAP = 0.75  # output pixels: free ends of runs this close are joined (see polylines.snap_ends)
HALO_COLOR_ON_TRANSPARENT = "#ffffff"


def visibility_scale(width: int, height: int) -> int:
    """Item-buffer pixels per output pixel: 1. The buffer only proposes candidate occluders;
    run ends are exact (:mod:`renderer.vector.visibility`), so a finer buffer buys nothing
    but its cost (it was 2 while run ends were placed by sampling it)."""
    return 1


@dataclass(frozen=True)
class Fill:
    """The surface under the lines: a PNG or traced tone regions (a hatch fill's lines are a
    layer of their own, added by the engine under the others)."""

    raster: bytes | None = None
    vector: list[Region] | None = None


def build_drawing(
    prepared: PreparedMesh, plan: FramePlan, items: NDArray[np.uint32] | None, scale: int,
    size: tuple[int, int], metadata: str, fill: Fill, layers: list[NDArray[np.uint32]] | None = None,
) -> Drawing:
    """The drawing of a vector ``plan`` (widths in output pixels) at ``size`` output pixels.

    ``items``: the item buffer at ``scale`` × ``size`` (``None`` when the plan removes no
    hidden lines: nothing is hidden). ``layers``: the peeled item layers at that size, when
    the plan draws hidden lines by occlusion level.
    """
    features = prepared.features
    screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, plan.view)
    drawn: list[LineLayer] = []
    hidden: list[Polylines] = []
    by_level: list[list[Polylines]] = [[] for _ in plan.hidden.levels]
    for line in plan.lines:
        ends = screen if line.points is None else Screen.ends(line.points, plan.view)
        faces = line.faces
        if faces is None and items is not None:
            faces = edge_faces_of(line.edges, features.edges, features.edge_faces)
        if items is None or faces is None:
            runs = all_visible(ends, line.edges)
        else:
            runs = edge_runs(screen, line.edges, faces, items, scale, ends=ends, neighbours=prepared.face_neighbours)
        seen = chain_runs(runs.select(True), line.edges, ends.points, snap=SNAP)
        seen = simplify(seen, SIMPLIFY_TOLERANCE)
        styled = None
        if line.stroke is not None:
            styled = Styled(style_strokes(seen, line.stroke, line.ink.width, depth_range(screen)), line.stroke.opacity)
        drawn.append(LineLayer(line.kind, Stroke(line.ink.color, line.ink.width), seen, styled=styled))
        if plan.hidden.drawn and plan.hidden.levels and faces is not None and layers is not None:
            pieces, level = occlusion_levels(screen, line.edges, faces, runs.select(False), layers, scale, ends=ends)
            for out, lp in zip(by_level, plan.hidden.levels, strict=True):
                keep = (level >= lp.lo) & (level <= lp.hi)
                picked = Runs(pieces.edge[keep], pieces.t0[keep], pieces.t1[keep], pieces.visible[keep])
                out.append(simplify(chain_runs(picked, line.edges, ends.points, snap=SNAP), SIMPLIFY_TOLERANCE))
        elif plan.hidden.drawn:
            behind = chain_runs(runs.select(False), line.edges, ends.points, snap=SNAP)
            hidden.append(simplify(behind, SIMPLIFY_TOLERANCE))
    if plan.halo is not None:
        color = HALO_COLOR_ON_TRANSPARENT if plan.background == "transparent" else plan.background
        drawn = [with_halo(layer, plan.halo, color) for layer in drawn]
    if hidden:
        h = plan.hidden
        drawn.insert(0, LineLayer("hidden", Stroke(h.ink.color, h.ink.width, h.dash), Polylines.concat(hidden)))
    for i, (lp, parts) in enumerate(zip(plan.hidden.levels, by_level, strict=True)):
        name = f"hidden-{lp.lo}" if lp.lo == lp.hi else f"hidden-{lp.lo}+" if lp.hi >= DEEPEST else f"hidden-{lp.lo}-{lp.hi}"
        drawn.insert(i, LineLayer(name, Stroke(lp.ink.color, lp.ink.width, lp.dash), Polylines.concat(parts)))
    width, height = size
    return Drawing(
        width=width, height=height,
        title=f"inkmesh render {width}x{height}",
        metadata=metadata,
        background=None if plan.background == "transparent" else plan.background,
        layers=drawn, raster_fill=fill.raster, vector_fill=fill.vector,
    )


def depth_range(screen: Screen) -> tuple[float, float]:
    """The mesh's nearest and farthest NDC depths (vertices in front of the eye)."""
    z = screen.points[screen.in_front, 2]
    return (float(z.min()), float(z.max())) if len(z) else (0.0, 1.0)


def styled_triangles(drawing: Drawing, plan: FramePlan) -> list[tuple[Floats, RGBA]]:
    """The styled layers of ``drawing`` as triangles (t, 3, 2) in output pixels with their
    colors (opacity folded into alpha): what the PNG draws of them."""
    inks = {line.kind: line.ink.rgba for line in plan.lines}
    out = []
    for layer in drawing.layers:
        if layer.styled is not None:
            r, g, b, a = inks[layer.name]  # type: ignore[index]
            out.append((layer.styled.strokes.triangles, (r, g, b, a * layer.styled.opacity)))
    return out


def only_styled(plan: FramePlan) -> FramePlan:
    """``plan`` with only its styled line types and no hidden lines: what the PNG takes from
    the vector drawing."""
    return replace(plan, lines=tuple(line for line in plan.lines if line.stroke is not None),
                   hidden=replace(plan.hidden, drawn=False, levels=()), halo=None)


def with_halo(layer: LineLayer, plan: HaloPlan, color: str) -> LineLayer:
    """Lines sorted far to near (mean NDC depth), each under a stroke of ``color`` as thick
    as the halo's cut, shortened by the halo's width at open ends when it shortens."""
    order = np.argsort(-layer.lines.mean_depth(), kind="stable")
    lines = layer.lines.take(order)
    halo_lines, of_line = trim(lines, plan.width if plan.shorten else 0.0)
    halo = Halo(halo_lines, of_line, Stroke(color, plan.thickness(layer.stroke.width)))
    return LineLayer(layer.name, layer.stroke, lines, halo)

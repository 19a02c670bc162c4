"""The vector drawing of one request: line sets -> visible/hidden runs -> chained, simplified
polylines in layers, with halos and the fill layer, ready for :func:`renderer.vector.svg.write_svg`.

The plan is :func:`renderer.plan.plan_frame`'s with ``vector=True``: its silhouettes are the
object-space edges whatever the raster ``method``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import partial

import numpy as np
from numpy.typing import NDArray

from renderer.plan import DEEPEST, FramePlan, HaloPlan, LinePlan
from renderer.prepared import PreparedMesh
from renderer.style import RGBA
from renderer.types import Edges
from renderer.vector import threads
from renderer.vector.fill import Region
from renderer.vector.polylines import Polylines, chain_runs, simplify, simplify_each, trim
from renderer.vector.strokes import style_strokes
from renderer.vector.svg import Drawing, Halo, LineLayer, Stroke, Styled
from renderer.vector.visibility import (
    RESOLVED_AREA,
    Prepass,
    Runs,
    Screen,
    all_visible,
    edge_faces_of,
    edge_prepass,
    edge_runs,
    occlusion_levels,
)

Floats = NDArray[np.float64]
SIMPLIFY_TOLERANCE = 0.1  # output pixels
SNAP = 0.75  # output pixels: free ends of runs this close are joined (see polylines.snap_ends)
HALO_COLOR_ON_TRANSPARENT = "#ffffff"
CHAIN_THREADS_RUNS = 20_000  # runs in all: fewer are chained in one thread (small arrays keep the GIL)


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
    size: tuple[int, int], metadata: str, fill: Fill, layers: list[NDArray[np.uint32]] | None = None, *,
    ahead: Ahead | None = None,
) -> Drawing:
    """The drawing of a vector ``plan`` (widths in output pixels) at ``size`` output pixels.

    ``items``: the item buffer at ``scale`` × ``size`` (``None`` when the plan removes no
    hidden lines: nothing is hidden). ``layers``: the peeled item layers at that size, when
    the plan draws hidden lines by occlusion level. ``ahead``: :func:`work_ahead` of this
    plan and buffer, when the caller made it (while the buffer was drawn).
    """
    screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, plan.view) if ahead is None else ahead.screen
    drawn: list[LineLayer] = []
    hidden: list[Polylines] = []
    by_level: list[list[Polylines]] = [[] for _ in plan.hidden.levels]
    traced = {} if items is None else mesh_edge_runs(prepared, plan.lines, screen, items, scale, ahead)
    sets: list[tuple[Screen, NDArray[np.int32] | None, Runs]] = []  # per line: its ends, faces, runs
    for i, line in enumerate(plan.lines):
        ends = screen if line.points is None else Screen.ends(line.points, plan.view)
        faces = line.faces
        if i in traced:
            faces, runs = traced[i]
        elif items is None or faces is None:
            runs = all_visible(ends, line.edges)
        else:
            runs = edge_runs(screen, line.edges, faces, items, scale, ends=ends,
                             neighbours=lambda: prepared.face_neighbours)
        sets.append((ends, faces, runs))
    by_levels = plan.hidden.drawn and bool(plan.hidden.levels) and layers is not None
    # every line's visible and hidden runs chained, each on its own (shared out between both
    # cores when there are many: threads.run_each), then all simplified in one call
    jobs = [(i, True) for i in range(len(sets))]
    jobs += [(i, False) for i, (_, faces, _) in enumerate(sets)
             if plan.hidden.drawn and not (by_levels and faces is not None)]
    chained = simplify_each(threads.run_each(
        [partial(chain_runs, sets[i][2].select(v), plan.lines[i].edges, sets[i][0].points, snap=SNAP)
         for i, v in jobs],
        [float(np.count_nonzero(sets[i][2].visible == v)) for i, v in jobs], CHAIN_THREADS_RUNS), SIMPLIFY_TOLERANCE)
    chains = dict(zip(jobs, chained, strict=True))
    for i, (line, (ends, faces, runs)) in enumerate(zip(plan.lines, sets, strict=True)):
        seen = chains[i, True]
        styled = None
        if line.stroke is not None:
            styled = Styled(style_strokes(seen, line.stroke, line.ink.width, depth_range(screen)), line.stroke.opacity)
        drawn.append(LineLayer(line.kind, Stroke(line.ink.color, line.ink.width), seen, styled=styled))
        if by_levels and faces is not None and layers is not None:
            pieces, level = occlusion_levels(screen, line.edges, faces, runs.select(False), layers, scale, ends=ends)
            for out, lp in zip(by_level, plan.hidden.levels, strict=True):
                keep = (level >= lp.lo) & (level <= lp.hi)
                picked = Runs(pieces.edge[keep], pieces.t0[keep], pieces.t1[keep], pieces.visible[keep])
                out.append(chained_runs(picked, line.edges, ends.points))
        elif plan.hidden.drawn:
            hidden.append(chains[i, False])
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


def chained_runs(runs: Runs, edges: Edges, points: Floats) -> Polylines:
    """Runs (one state) on ``edges`` (vertex positions ``points``) chained, their free ends
    within ``SNAP`` joined, simplified to ``SIMPLIFY_TOLERANCE``."""
    return simplify(chain_runs(runs, edges, points, snap=SNAP), SIMPLIFY_TOLERANCE)


@dataclass(frozen=True, eq=False)
class Ahead:
    """The drawing's work that needs no item buffer (:func:`work_ahead`): the mesh
    projected, and its mesh-edge line sets' edges (k, 2), faces (k, 2) and
    :class:`~renderer.vector.visibility.Prepass` (None: the plan has none)."""

    screen: Screen
    edges: Edges | None = None
    faces: NDArray[np.int32] | None = None
    prepass: Prepass | None = None


def work_ahead(prepared: PreparedMesh, plan: FramePlan, shape: tuple[int, int], scale: int) -> Ahead:
    """:class:`Ahead` of ``plan`` for an item buffer of ``shape`` (H, W) at ``scale``: what
    a caller does on another core while the driver draws the buffer. The vertex rings are
    made unless the buffer cannot resolve the faces (its covered pixels are at most the
    projected mesh's box: fewer than ``RESOLVED_AREA`` per front face there, none made)."""
    screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, plan.view)
    at = [i for i, line in enumerate(plan.lines) if line.points is None and line.faces is None]
    if not at:
        return Ahead(screen)
    features = prepared.features
    edges = np.concatenate([plan.lines[i].edges for i in at])
    faces = edge_faces_of(edges, features.edges, features.edge_faces)
    xy = screen.points[screen.in_front, :2]
    h, w = shape
    box = 0.0
    if len(xy):
        x0, y0 = np.maximum(xy.min(axis=0), 0.0)
        x1, y1 = np.minimum(xy.max(axis=0) + 1.0, (w / scale, h / scale))
        box = max(float(x1 - x0), 0.0) * max(float(y1 - y0), 0.0)
    may_resolve = 2.0 * box / max(len(prepared.mesh.faces), 1) >= RESOLVED_AREA
    return Ahead(screen, edges, faces, edge_prepass(screen, edges, shape, scale, rings=may_resolve))


def mesh_edge_runs(prepared: PreparedMesh, lines: tuple[LinePlan, ...], screen: Screen, items: NDArray[np.uint32],
                   scale: int, ahead: Ahead | None = None) -> dict[int, tuple[NDArray[np.int32], Runs]]:
    """Per line set of mesh edges (index in ``lines``), its edges' faces and runs against
    ``items``, traced as one job (both cores, one scan for the vertex rings): an edge's runs
    depend on that edge alone, so they are those of a job per set. ``ahead``: the
    :func:`work_ahead` of these lines, when made."""
    at = [i for i, line in enumerate(lines) if line.points is None and line.faces is None]
    if not at:
        return {}
    features = prepared.features
    if ahead is not None and ahead.edges is not None and ahead.faces is not None:
        edges, faces, prepass = ahead.edges, ahead.faces, ahead.prepass
    else:
        edges = np.concatenate([lines[i].edges for i in at])
        faces = edge_faces_of(edges, features.edges, features.edge_faces)
        prepass = None
    runs = edge_runs(screen, edges, faces, items, scale, neighbours=lambda: prepared.face_neighbours,
                     prepass=prepass)
    bounds = np.cumsum([0, *(len(lines[i].edges) for i in at)])
    cut = np.searchsorted(runs.edge, bounds)  # runs are in edge order
    out = {}
    for k, i in enumerate(at):
        part = slice(int(cut[k]), int(cut[k + 1]))
        first = int(bounds[k])
        out[i] = (faces[first:int(bounds[k + 1])],
                  Runs(runs.edge[part] - first, runs.t0[part], runs.t1[part], runs.visible[part]))
    return out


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

"""A drawing on paper: pen order per layer, then every coordinate and width scaled from
output pixels into the page's unit and moved to its place on the page.

Coordinates are written in the page's unit (``viewBox = 0 0 W H``, ``width = "W mm"``), not
under a transform, so what a plotter tool reads is what the file says.
"""

from __future__ import annotations

from dataclasses import replace

from renderer.plan import MERGE_TOLERANCE, PEN_SIMPLIFY, PagePlan
from renderer.vector.fill import Region
from renderer.vector.pen_order import optimize
from renderer.vector.polylines import Polylines
from renderer.vector.svg import Drawing, Halo, LineLayer, Page, Stroke


def on_page(d: Drawing, plan: PagePlan) -> Drawing:
    """``d`` (output pixels) on the page of ``plan``: pen order first (layers without halos;
    a halo layer's far-to-near order is what makes its halos work), then placed."""
    layers = d.layers
    if plan.optimize:
        layers = [layer if layer.halo is not None else
                  replace(layer, lines=optimize(layer.lines, merge=MERGE_TOLERANCE, tolerance=PEN_SIMPLIFY))
                  for layer in layers]
    if plan.identity:
        return replace(d, layers=layers)
    k, (ox, oy) = plan.scale, plan.offset

    def move(lines: Polylines) -> Polylines:
        points = lines.points.copy()
        points[:, :2] = points[:, :2] * k + (ox, oy)
        return Polylines(points, lines.offsets, lines.closed)

    def stroke(s: Stroke) -> Stroke:
        return Stroke(s.color, s.width * k, s.dash * k)

    def layer(g: LineLayer) -> LineLayer:
        halo = None if g.halo is None else Halo(move(g.halo.lines), g.halo.of_line, stroke(g.halo.stroke))
        return LineLayer(g.name, stroke(g.stroke), move(g.lines), halo)

    regions = None if d.vector_fill is None else [Region(r.color, move(r.rings)) for r in d.vector_fill]
    box = (float(ox), float(oy), float(d.width * k), float(d.height * k))
    return replace(d, layers=[layer(g) for g in layers], vector_fill=regions,
                   page=Page(plan.width, plan.height, "" if plan.unit == "px" else plan.unit, plan.decimals, box))

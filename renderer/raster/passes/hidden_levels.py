"""Hidden lines by occlusion level (``hidden.levels``, ``style_by_level``), PNG side.

The mesh's first ``LAYERS`` surfaces are peeled into depth textures
(:class:`renderer.gl.peel.DepthPeel`); each level range of the plan then draws every line set
with the complementary depth test (``>``, as :mod:`hidden_line`) in the ``lines_level``
program, which counts the layers nearer than each fragment and keeps those at its levels.
"""

from __future__ import annotations

from collections.abc import Sequence

from renderer.gl.peel import DepthPeel
from renderer.gl.shaders import uniform
from renderer.plan import HiddenPlan, LinePlan
from renderer.raster.passes.lines import LineStroke, draw_line, line_state
from renderer.raster.target import PassTarget

# Window depth a layer must be nearer than a line fragment to count as in front of it: the
# line's own surface sits just behind it (lines are pulled forward, and a wide quad over a
# sloped face has its centre line's depth), other surfaces are farther apart.
LEVEL_EPS = 2e-3


def draw_hidden_levels(t: PassTarget, lines: Sequence[LinePlan], hidden: HiddenPlan) -> None:
    peel: DepthPeel = t.cache.lru("depth_peel", 2, lambda p: p.release()).get_or_make(
        t.size, lambda: DepthPeel(t.ctx, *t.size))
    peel.peel(t.programs["peel"], t.gpu, t.view.mvp)
    t.ctx.viewport = (0, 0, *t.size)
    program = t.programs["lines_level"]
    for unit, depth in enumerate(peel.depths, start=1):
        depth.use(unit)
        uniform(program, f"u_layer{unit - 1}").value = unit
    uniform(program, "u_level_eps").value = LEVEL_EPS
    with t.state(line_state(">")):
        for level in hidden.levels:
            uniform(program, "u_level_lo").value = level.lo
            uniform(program, "u_level_hi").value = level.hi
            stroke = LineStroke.of(level.ink, dash=level.dash)
            for line in lines:
                draw_line(t, line, stroke, program="lines_level")

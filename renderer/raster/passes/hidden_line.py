"""Hidden lines, the lecture's step 3: the lines again with the complementary depth test.

The lecture says "z-test not equal"; lines sit on or in front of the offset fill where
visible, so the complement of the visible test (``<=``) is ``>``: exactly the fragments
behind the surface (or behind a halo).
"""

from __future__ import annotations

from collections.abc import Sequence

from renderer.plan import HiddenPlan, LinePlan
from renderer.raster.passes.lines import LineStroke, draw_line, line_state
from renderer.raster.target import PassTarget


def draw_hidden(t: PassTarget, lines: Sequence[LinePlan], hidden: HiddenPlan) -> None:
    stroke = LineStroke.of(hidden.ink, dash=hidden.dash)
    with t.state(line_state(">")):
        for line in lines:
            draw_line(t, line, stroke)


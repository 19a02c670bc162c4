"""Hidden lines, the lecture's step 3: the lines again with the complementary depth test.

The lecture says "z-test not equal"; lines sit on or in front of the offset fill where
visible, so the complement of the visible test (``<=``) is ``>``: exactly the fragments
behind the surface (or behind a halo).
"""

from __future__ import annotations

from collections.abc import Sequence

from api_schemas.lines import Hidden
from renderer.raster.passes.lines import LineStroke, LineTarget, draw_edges
from renderer.style import rgba
from renderer.linesets import LineSet


def draw_hidden(lt: LineTarget, sets: Sequence[LineSet], hidden: Hidden, scale: int) -> None:
    dash = hidden.dash * scale if hidden.mode == "dashed" else 0.0
    stroke = LineStroke(hidden.width * scale, rgba(hidden.color), dash=dash)
    for s in sets:
        draw_edges(lt, s.edges, stroke, depth_func=">", cache_key=s.cache_key)

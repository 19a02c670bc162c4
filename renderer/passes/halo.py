"""Haloing (the lecture's two steps): thick lines into depth only, then the lines.

Step 1 is this pass: every line as a quad of ``width + 2 × halo`` pixels written to the
z-buffer with polygon offset (pushed back, so the line itself still passes step 2) and color
writes off. A line that passes behind a nearer one then fails the depth test within the halo
around it. With ``shorten`` the thick lines lose ``halo`` pixels at both ends, so lines that
meet at a corner do not cut each other there.
"""

from __future__ import annotations

from collections.abc import Sequence

import moderngl

from api_schemas.lines import Halo, Offset
from renderer.gl.targets import set_write_masks
from renderer.passes.lines import DEPTH_BIAS, LineStroke, LineTarget, draw_edges
from renderer.types import Edges

# The thick lines sit this much NDC depth behind the lines, on top of the polygon offset:
# lines nearer to each other than this (the segments of one chain, lines meeting at a
# vertex) do not cut each other; a line farther behind is cut within the halo.
HALO_DEPTH_GAP = 2e-3


def draw_halo_depth(
    lt: LineTarget, fbo: moderngl.Framebuffer, sets: Sequence[tuple[Edges, float]],
    halo: Halo, offset: Offset, scale: int,
) -> None:
    """``sets``: (edges, line width in framebuffer pixels) per line type."""
    width = halo.width * scale
    set_write_masks(fbo, color=False, depth=True)
    lt.ctx.polygon_offset = (offset.factor, offset.units)
    for edges, line_width in sets:
        stroke = LineStroke(line_width + 2 * width, (0.0, 0.0, 0.0, 1.0),
                            shorten=width if halo.shorten else 0.0,
                            depth_bias=DEPTH_BIAS - HALO_DEPTH_GAP)
        draw_edges(lt, edges, stroke, depth_func="<", blend=False)
    lt.ctx.polygon_offset = (0.0, 0.0)
    set_write_masks(fbo, color=True, depth=False)

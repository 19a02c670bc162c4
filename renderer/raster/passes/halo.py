"""Haloing (the lecture's two steps): thick lines into depth only, then the lines.

Step 1 is this pass: every line as a quad of ``width + 2 × halo`` pixels written to the
z-buffer, pushed back (polygon offset plus a small depth gap, so the line itself and the
other segments of its own chain still pass step 2) with color writes off. A line that
passes behind a nearer one then fails the depth test within the halo around it.

Thick lines hide visible lines that meet them at corners; the lecture shortens them. Here
a thick line is shortened (by its cap radius plus the halo) only at endpoints where lines
meet: vertices used by one or by more than two of the drawn edges. A vertex inside a chain
(two edges) is not a corner of the drawing, and trimming there would strip the halo off
every short segment of a curve.
"""

from __future__ import annotations

from collections.abc import Sequence

import moderngl
import numpy as np

from api_schemas.lines import Halo, Offset
from renderer.gl.targets import set_write_masks
from renderer.raster.passes.lines import LineStroke, LineTarget, set_line_uniforms
from renderer.types import Edges, Points

# The thick lines sit this far behind the lines (fraction of the bounding-sphere radius,
# along each eye ray), on top of the polygon offset: lines nearer to each other than this
# (the segments of one chain, lines meeting at a vertex) do not cut each other; a line
# farther behind is cut within the halo.
HALO_DEPTH_GAP = 0.02


def corner_ends(edge_sets: Sequence[Edges], n_vertices: int) -> list[np.ndarray]:
    """Per set, (k, 2) bool: endpoints at a corner of the drawing (valence != 2 over all sets)."""
    if not edge_sets:
        return []
    valence = np.bincount(np.concatenate([e.ravel() for e in edge_sets]), minlength=n_vertices)
    return [valence[e] != 2 for e in edge_sets]


def draw_halo_depth(
    lt: LineTarget, fbo: moderngl.Framebuffer, vertices: Points,
    sets: Sequence[tuple[Edges, float]], halo: Halo, offset: Offset, scale: int, radius: float,
) -> None:
    """``sets``: (edges, line width in framebuffer pixels) per line type."""
    width = halo.width * scale
    set_write_masks(fbo, color=False, depth=True)
    ctx = lt.ctx
    ctx.polygon_offset = (offset.factor, offset.units)
    ctx.enable(moderngl.DEPTH_TEST)
    ctx.disable(moderngl.BLEND)
    ctx.depth_func = "<"
    ends = corner_ends([e for e, _ in sets], len(vertices))
    for (edges, line_width), corner in zip(sets, ends):
        if len(edges) == 0:
            continue
        thick = line_width + 2 * width
        stroke = LineStroke(thick, (0.0, 0.0, 0.0, 1.0),
                            shorten=(thick / 2 + 1 + width) if halo.shorten else 0.0,
                            push=HALO_DEPTH_GAP * radius)
        set_line_uniforms(lt, stroke)
        # Non-indexed endpoints with their shorten flags: (2k, 4) = position, flag.
        data = np.hstack([vertices[edges.ravel()], corner.reshape(-1, 1)]).astype(np.float32)
        buffer = ctx.buffer(np.ascontiguousarray(data).tobytes())
        vao = ctx.vertex_array(lt.program, [(buffer, "3f 1f", "in_position", "in_shorten")])
        vao.render(moderngl.LINES)
        vao.release()
        buffer.release()
    ctx.polygon_offset = (0.0, 0.0)
    set_write_masks(fbo, color=True, depth=False)

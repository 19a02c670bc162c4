"""Haloing (the lecture's two steps): thick lines into depth only, then the lines.

Step 1 is this pass: every line as a quad of the halo's thickness (:meth:`HaloPlan.thickness`)
written to the z-buffer, pushed back (polygon offset plus a small depth gap, so the line
itself and the other segments of its own chain still pass step 2; silhouettes by a gap
relative to the halo's width, see ``HALO_DEPTH_SLOPE``) with color writes off. A line that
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

from renderer.gl.state import GLState
from renderer.plan import HaloPlan, LinePlan, PolygonOffset
from renderer.raster.passes.lines import LineStroke, set_line_uniforms
from renderer.raster.target import PassTarget
from renderer.types import Edges, Points

# The thick lines sit this far behind the lines (fraction of the bounding-sphere radius,
# along each eye ray), on top of the polygon offset: lines nearer to each other than this
# (the segments of one chain, lines meeting at a vertex) do not cut each other; a line
# farther behind is cut within the halo.
HALO_DEPTH_GAP = 0.02
# Silhouettes' thick lines sit at least this many times the halo's thickness in pixels
# farther (as view units at the line's depth): a line is cut only by outlines clearly in
# front of it. At an outline the surface is edge-on, so depth is ill-conditioned there:
# outlines of scanned meshes are many fragments zig-zagging in depth along the rim, and
# neighbours within a halo's width differ in depth by up to a few such widths; they must
# not cut each other. Lines crossing behind others by more (a box's back edges, the
# fandisk's far side) are still cut; creases and the other lines keep the fixed gap.
HALO_DEPTH_SLOPE = 4.0


def corner_ends(edge_sets: Sequence[Edges], n_vertices: int) -> list[np.ndarray]:
    """Per set, (k, 2) bool: endpoints at a corner of the drawing (valence != 2 over all sets)."""
    if not edge_sets:
        return []
    valence = np.bincount(np.concatenate([e.ravel() for e in edge_sets]), minlength=n_vertices)
    return [valence[e] != 2 for e in edge_sets]


def line_corners(lines: Sequence[LinePlan], n_vertices: int) -> list[np.ndarray]:
    """:func:`corner_ends` of every line, those over the mesh's vertices counted together,
    each with points of its own (curves crossing faces) counted alone."""
    mesh = [i for i, line in enumerate(lines) if line.points is None]
    out: dict[int, np.ndarray] = dict(zip(mesh, corner_ends([lines[i].edges for i in mesh], n_vertices), strict=True))
    for i, line in enumerate(lines):
        if line.points is not None:
            out[i] = corner_ends([line.edges], len(line.points))[0]
    return [out[i] for i in range(len(lines))]


def draw_halo_depth(t: PassTarget, vertices: Points, lines: Sequence[LinePlan], halo: HaloPlan,
                    offset: PolygonOffset, radius: float) -> None:
    """Every line of ``lines`` as its halo's thick line into the depth buffer only."""
    ctx = t.ctx
    ends = line_corners(lines, len(vertices))
    state = GLState(depth_func="<", color_write=False, polygon_offset=(offset.factor, offset.units))
    with t.state(state):
        for line, corner in zip(lines, ends, strict=True):
            if len(line.edges) == 0:
                continue
            thick = halo.thickness(line.ink.width)
            stroke = LineStroke(thick, (0.0, 0.0, 0.0, 1.0),
                                shorten=(thick / 2 + 1 + halo.width) if halo.shorten else 0.0,
                                push=HALO_DEPTH_GAP * radius,
                                push_px=HALO_DEPTH_SLOPE * thick if line.kind == "silhouette" else 0.0)
            program = set_line_uniforms(t, stroke)
            # Non-indexed endpoints with their shorten flags: (2k, 4) = position, flag.
            points = vertices if line.points is None else line.points
            data = np.hstack([points[line.edges.ravel()], corner.reshape(-1, 1)]).astype(np.float32)
            buffer = ctx.buffer(np.ascontiguousarray(data).tobytes())
            vao = ctx.vertex_array(program, [(buffer, "3f 1f", "in_position", "in_shorten")])
            vao.render(moderngl.LINES)
            vao.release()
            buffer.release()

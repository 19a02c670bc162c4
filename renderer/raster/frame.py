"""One frame: the passes a :class:`renderer.plan.FramePlan` asks for, in order.

1. Surface: the fill with polygon offset, writing depth (hidden-line step 1; with fill
   ``none`` color writes are off). Under ``hidden.mode = show`` it writes no depth at all.
   The ``stencil`` and ``texture`` wireframe methods replace this pass with their own.
   At AA 1 the polygon-offset wireframe's edges with a face each side are inked by this
   pass (``passes/wire_edges.py``); step 5 draws the rest of its edges as quads.
2. Silhouettes that are passes rather than edges (texture, back faces, image space); the
   texture silhouette's ink and the image-space G-buffer are drawn by the fill itself where
   the fill can carry them.
3. Halo depth: thick lines into the z-buffer only.
4. Hidden lines (``dashed``/``faint``): every line set with the complementary depth test;
   by occlusion level (depth peeling) when the plan selects levels.
5. Visible lines, depth-tested: wireframe, creases, boundaries, object-space silhouettes.
   This pass and the back-face lines drop the quads the surface hides wholly, against the
   frame's occlusion tiles (``passes/occlusion.py``, made on first use after step 1).

Styled strokes (``lines.<type>.stroke``) come last, drawn by
:func:`renderer.raster.passes.strokes.draw_strokes` over this frame once the vector
drawing has traced them (the frame rasterises meanwhile).

Each pass states its GL state (``renderer/gl/state.py``) and leaves the baseline behind.
"""

from __future__ import annotations

from renderer.plan import FramePlan
from renderer.prepared import PreparedMesh
from renderer.raster.passes.fill import draw_fill
from renderer.raster.passes.halo import draw_halo_depth
from renderer.raster.passes.hidden_levels import draw_hidden_levels
from renderer.raster.passes.hidden_line import draw_hidden
from renderer.raster.passes.lines import draw_visible
from renderer.raster.passes.lines_stencil import draw_stencil_wireframe
from renderer.raster.passes.silhouette import carried_by_fill, draw_silhouette_pass
from renderer.raster.passes.wire_edges import folds_wireframe, quad_lines, split_wireframe
from renderer.raster.target import PassTarget


def draw_frame(t: PassTarget, prepared: PreparedMesh, plan: FramePlan) -> None:
    """Draw ``plan`` into ``t`` (cleared first), but for its styled strokes."""
    surface = plan.surface
    lines = plan.lines
    carried = carried_by_fill(t, surface, plan.silhouette_pass)
    if surface.method == "stencil_wireframe":
        assert surface.wire is not None
        draw_stencil_wireframe(t, prepared, surface, plan.light, surface.wire)
    elif surface.method != "none":
        sides = split_wireframe(prepared, plan) if folds_wireframe(t, plan, carried) else None
        draw_fill(t, prepared, surface, plan.light, plan.silhouette_pass if carried else None, sides)
        if sides is not None:
            lines = quad_lines(plan, sides)
    if plan.silhouette_pass is not None:
        draw_silhouette_pass(t, prepared, plan.silhouette_pass, plan.line_offset, carried=carried)
    if plan.halo is not None:
        draw_halo_depth(t, prepared.mesh.vertices, plan.lines, plan.halo, plan.line_offset, prepared.radius)
    if plan.hidden.drawn and plan.hidden.levels:
        draw_hidden_levels(t, plan.lines, plan.hidden)
    elif plan.hidden.drawn:
        draw_hidden(t, plan.lines, plan.hidden)
    draw_visible(t, lines)

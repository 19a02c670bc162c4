"""Silhouette methods that are passes of their own, dispatched by method. ``object_space``
is an edge set, drawn with the other lines (``renderer/linesets.py``).

Where the fill can, it does part of a method's work in its own pass (:func:`carried_by_fill`):
the texture method's ink is drawn by the fill itself, the image-space method's G-buffer is
the fill's second output.

Each pass runs after the fill, over the depth it wrote (fill ``none`` writes depth with
color masked), blends its ink "over" as the line passes do (premultiplied onto a transparent
background), writes no depth, and states its GL state (``renderer/gl/state.py``). Widths in
the plan are framebuffer pixels.
"""

from __future__ import annotations

from api_schemas.lines import BackfaceFill, BackfaceLines, ImageSpace, TextureSilhouette
from renderer.plan import PolygonOffset, SilhouettePass, SurfacePlan
from renderer.prepared import PreparedMesh
from renderer.raster.passes.image_space import draw_image_space, gbuffer_in_fill
from renderer.raster.passes.silhouette_backface import draw_backface_fill, draw_backface_lines
from renderer.raster.passes.silhouette_texture import draw_texture_silhouette, folds_into_fill
from renderer.raster.target import PassTarget


def carried_by_fill(t: PassTarget, surface: SurfacePlan, sil: SilhouettePass | None) -> bool:
    """Whether the fill of ``surface`` does the surface work of ``sil`` in its own pass: the
    texture method's ink (all of it), or the image-space method's G-buffer (its first step)."""
    return folds_into_fill(surface, sil) or gbuffer_in_fill(t, surface, sil)


def draw_silhouette_pass(t: PassTarget, prepared: PreparedMesh, sil: SilhouettePass,
                         offset: PolygonOffset, *, carried: bool = False) -> None:
    """Draw ``sil`` into ``t.fbo``. ``offset``: the request's ``lines.offset`` (the fill was
    pushed back by at least this much); ``carried``: the fill did this method's surface work
    (:func:`carried_by_fill`)."""
    style = sil.style
    if isinstance(style, TextureSilhouette):
        if not carried:
            draw_texture_silhouette(t, prepared, sil, offset)
    elif isinstance(style, BackfaceLines):
        draw_backface_lines(t, prepared, sil, offset)
    elif isinstance(style, BackfaceFill):
        draw_backface_fill(t, prepared, sil)
    elif isinstance(style, ImageSpace):
        draw_image_space(t, prepared, style, sil, gbuffer_drawn=carried)

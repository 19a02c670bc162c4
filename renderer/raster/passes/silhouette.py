"""Silhouette methods that are passes of their own, dispatched by method. ``object_space``
is an edge set, drawn with the other lines (``renderer/linesets.py``).

Each pass runs after the fill, over the depth it wrote (fill ``none`` writes depth with
color masked), blends its ink "over" as the line passes do (premultiplied onto a transparent
background), writes no depth, and states its GL state (``renderer/gl/state.py``). Widths in
the plan are framebuffer pixels.
"""

from __future__ import annotations

from api_schemas.lines import BackfaceFill, BackfaceLines, ImageSpace, TextureSilhouette
from renderer.plan import PolygonOffset, SilhouettePass
from renderer.prepared import PreparedMesh
from renderer.raster.passes.image_space import draw_image_space
from renderer.raster.passes.silhouette_backface import draw_backface_fill, draw_backface_lines
from renderer.raster.passes.silhouette_texture import draw_texture_silhouette
from renderer.raster.target import PassTarget


def draw_silhouette_pass(t: PassTarget, prepared: PreparedMesh, sil: SilhouettePass,
                         offset: PolygonOffset) -> None:
    """Draw ``sil`` into ``t.fbo``. ``offset``: the request's ``lines.offset`` (the fill was
    pushed back by at least this much)."""
    style = sil.style
    if isinstance(style, TextureSilhouette):
        draw_texture_silhouette(t, prepared, sil, offset)
    elif isinstance(style, BackfaceLines):
        draw_backface_lines(t, prepared, sil, offset)
    elif isinstance(style, BackfaceFill):
        draw_backface_fill(t, prepared, sil)
    elif isinstance(style, ImageSpace):
        draw_image_space(t, prepared, style, sil)

"""Silhouette methods that are passes of their own, dispatched by method. ``object_space``
is an edge set, drawn with the other lines (``renderer/linesets.py``).

Each pass runs after the fill, over the depth it wrote (fill ``none`` writes depth with
color masked), blends its ink "over" as the line passes do (premultiplied onto a transparent
background), writes no depth, and leaves the state as the fill left it: depth test on with
``<``, blending and culling off, no polygon offset, ``fc.fbo`` bound. Widths are output
pixels, × ``fc.scale`` in the framebuffer.
"""

from __future__ import annotations

from api_schemas.lines import (
    BackfaceFill, BackfaceLines, ImageSpace, ObjectSpace, Offset, Silhouette, TextureSilhouette,
)
from renderer.camera import View
from renderer.gl.buffers import GpuMesh
from renderer.raster.passes.fill import FillContext
from renderer.raster.passes.image_space import draw_image_space
from renderer.raster.passes.silhouette_backface import draw_backface_fill, draw_backface_lines
from renderer.raster.passes.silhouette_texture import draw_texture_silhouette
from renderer.prepared import PreparedMesh


def draw_silhouette_pass(
    fc: FillContext, prepared: PreparedMesh, gpu: GpuMesh, view: View,
    silhouette: Silhouette, offset: Offset,
) -> None:
    """Draw ``silhouette`` into ``fc.fbo`` unless it is ``object_space``. ``offset``: the
    request's ``lines.offset`` (the fill was pushed back by at least this much)."""
    if isinstance(silhouette, ObjectSpace):
        return
    if isinstance(silhouette, TextureSilhouette):
        draw_texture_silhouette(fc, prepared, gpu, view, silhouette, offset)
    elif isinstance(silhouette, BackfaceLines):
        draw_backface_lines(fc, prepared, gpu, view, silhouette, offset)
    elif isinstance(silhouette, BackfaceFill):
        draw_backface_fill(fc, prepared, gpu, view, silhouette)
    elif isinstance(silhouette, ImageSpace):
        draw_image_space(fc, prepared, gpu, view, silhouette)

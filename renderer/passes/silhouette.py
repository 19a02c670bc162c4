"""Silhouette methods that are passes of their own (``object_space`` is an edge set, drawn
with the other lines): dispatch by method."""

from __future__ import annotations

from api_schemas.lines import Offset, ObjectSpace, Silhouette
from renderer.camera import View
from renderer.errors import RenderError
from renderer.gl.buffers import GpuMesh
from renderer.passes.fill import FillContext
from renderer.prepared import PreparedMesh


def draw_silhouette_pass(
    fc: FillContext, prepared: PreparedMesh, gpu: GpuMesh, view: View,
    silhouette: Silhouette, offset: Offset,
) -> None:
    if isinstance(silhouette, ObjectSpace):
        return
    raise RenderError(f"silhouette method {silhouette.method!r} is not available yet")

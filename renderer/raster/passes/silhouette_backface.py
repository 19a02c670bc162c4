"""Silhouettes from back faces (the lecture's "renderização direta com back faces").

The fill has drawn the front faces; then either

- ``backface_lines`` (alternative 1): the edges of back faces as lines of ``width``,
  pulled toward the viewer with polygon offset (those of back faces turned well away are
  hidden by the front faces and skipped, see ``NEAR_TANGENT``). Only the lines near the outline escape the
  front faces: the outer half of each line shows beyond the outline, and inside it as much
  as the offset lets through where the surface turns away. That depends on the depth slope
  there, so the thickness varies (the lecture's "pode variar espessura").
- ``backface_fill`` (alternative 2, the "inverted hull"): the back faces filled in the
  line color, each vertex pushed outward along its smooth normal by ``offset`` pixels'
  worth of distance at its own depth. The front faces cover the hull except a band about
  ``offset`` pixels wide beyond the outline (and beyond inner contours over farther
  surface): the offset is the thickness, the same in pixels near and far. The normals are
  the position-merged smooth ones, so the hull does not tear at hard edges where the
  shading normals split (the classic inverted-hull failure). Pushing along the normal, not
  only sideways on screen, moves back faces that point away from the eye further back, so
  back faces in folds stay behind the front faces.
"""

from __future__ import annotations

import moderngl
import numpy as np

from api_schemas.lines import BackfaceFill, BackfaceLines, Offset
from renderer.camera import View
from renderer.features import MeshFeatures
from renderer.gl.buffers import GpuMesh
from renderer.gl.targets import set_write_masks
from renderer.raster.passes.fill import FillContext
from renderer.raster.passes.lines import LineStroke, LineTarget, draw_edges, blend_over
from renderer.prepared import PreparedMesh
from renderer.style import rgba
from renderer.types import Edges
from renderer.gl.shaders import uniform


# Back faces turned further from the eye than this (|n·v| of the face) lie well inside the
# outline on screen (a pixel or two from it, |n·v| ≈ sqrt(2 d / R) on a surface of screen
# radius R px): their lines are hidden by the front faces, so they are not drawn.
NEAR_TANGENT = 0.5


def back_face_edges(features: MeshFeatures, facing: np.ndarray, nv: np.ndarray) -> Edges:
    """Edges of back faces that can show: silhouette edges (one front face) and edges of a
    near-tangent back face (``|n·v| < NEAR_TANGENT``).

    Parameters
    ----------
    facing : (f,) bool, front-facing faces.
    nv : (f,) float, face normal · unit view vector (toward the eye).

    Returns
    -------
    (k, 2) int32, rows sorted.
    """
    ef = features.edge_faces
    f0, f1 = ef[:, 0], ef[:, 1]  # every edge has a first face; -1: no second one
    second = f1 >= 0
    f1 = np.where(second, f1, f0)
    near = ~facing & (np.abs(nv) < NEAR_TANGENT)  # (f,) near-tangent back faces
    keep = near[f0] | near[f1] | (second & (facing[f0] != facing[f1]))
    edges: Edges = features.edges[keep]
    return edges


def face_view_cosines(prepared: PreparedMesh, view: View) -> np.ndarray:
    """(f,) float: face normal · unit vector toward the eye (per face, as front_facing)."""
    toward = (-view.forward[None, :] if view.orthographic
              else view.eye[None, :] - prepared.centroids)
    toward = toward / np.maximum(np.linalg.norm(toward, axis=1, keepdims=True), 1e-30)
    nv: np.ndarray = np.einsum("ij,ij->i", prepared.features.face_normals, toward)
    return nv


def draw_backface_lines(
    fc: FillContext, prepared: PreparedMesh, gpu: GpuMesh, view: View, style: BackfaceLines,
    offset: Offset,
) -> None:
    """Back-face edges as lines of ``style.width`` output px, depth-tested ``<=`` and pulled
    toward the viewer by ``offset`` (factor scaled by the line's reach, as the fill's push)."""
    nv = face_view_cosines(prepared, view)
    edges = back_face_edges(prepared.features, nv > 0, nv)  # the sign is front_facing's test
    width = style.width * fc.scale
    reach = width / 2 + 1
    lt = LineTarget(fc.ctx, fc.programs["lines"], gpu, view, fc.size)
    depth_writes = fc.fbo.depth_mask
    set_write_masks(fc.fbo, color=True, depth=False)
    fc.ctx.polygon_offset = (-offset.factor * reach, -offset.units)
    draw_edges(lt, edges, LineStroke(width=width, color=rgba(style.color)))
    fc.ctx.polygon_offset = (0.0, 0.0)
    fc.ctx.depth_func = "<"
    fc.ctx.disable(moderngl.BLEND)
    set_write_masks(fc.fbo, color=True, depth=depth_writes)


def draw_backface_fill(
    fc: FillContext, prepared: PreparedMesh, gpu: GpuMesh, view: View, style: BackfaceFill
) -> None:
    """The inverted hull: back faces (GL winding, counter-clockwise front) in ``style.color``
    pushed out by ``style.offset`` output px (default ``style.width``), depth-tested ``<=``,
    no depth written."""
    ctx = fc.ctx
    push = (style.width if style.offset is None else style.offset) * fc.scale
    program = fc.programs["silhouette_hull"]
    uniform(program, "u_view").write(view.view.T.astype("f4").tobytes())
    uniform(program, "u_proj").write(view.proj.T.astype("f4").tobytes())
    uniform(program, "u_viewport").value = (float(fc.size[0]), float(fc.size[1]))
    uniform(program, "u_offset").value = push
    uniform(program, "u_color").value = rgba(style.color)
    depth_writes = fc.fbo.depth_mask
    set_write_masks(fc.fbo, color=True, depth=False)
    ctx.enable(moderngl.DEPTH_TEST | moderngl.BLEND | moderngl.CULL_FACE)
    ctx.front_face = "ccw"
    ctx.cull_face = "front"
    ctx.depth_func = "<="
    blend_over(ctx)
    gpu.smooth_vao(program, prepared.features.vertex_normals).render(moderngl.TRIANGLES)
    ctx.cull_face = "back"
    ctx.disable(moderngl.CULL_FACE | moderngl.BLEND)
    ctx.depth_func = "<"
    set_write_masks(fc.fbo, color=True, depth=depth_writes)

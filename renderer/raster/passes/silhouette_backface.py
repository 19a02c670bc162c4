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

from renderer.camera import view_cosines
from renderer.features import MeshFeatures
from renderer.gl.shaders import uniform, write_matrix
from renderer.gl.state import GLState
from renderer.plan import PolygonOffset, SilhouettePass
from renderer.prepared import PreparedMesh
from renderer.raster.passes.lines import LineStroke, draw_edges, line_state
from renderer.raster.target import PassTarget
from renderer.types import Edges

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


def draw_backface_lines(t: PassTarget, prepared: PreparedMesh, sil: SilhouettePass,
                        offset: PolygonOffset) -> None:
    """Back-face edges as lines of ``sil.ink``, depth-tested ``<=`` and pulled toward the
    viewer by ``offset`` (factor scaled by the line's reach, as the fill's push).

    Most of each line's quad lies behind the front faces: the program that never discards
    (``lines_blend``) lets those fragments be rejected before shading, and the occlusion
    tiles drop the quads hidden wholly (most of them)."""
    nv = view_cosines(t.view, prepared.features.face_normals, prepared.centroids)
    edges = back_face_edges(prepared.features, nv > 0, nv)  # the sign is front_facing's test
    reach = sil.ink.width / 2 + 1
    tiles = t.occlusion_tiles(len(edges))
    with t.state(line_state("<=", polygon_offset=(-offset.factor * reach, -offset.units))):
        draw_edges(t, edges, LineStroke.of(sil.ink), program="lines_blend", tiles=tiles)


def draw_backface_fill(t: PassTarget, prepared: PreparedMesh, sil: SilhouettePass) -> None:
    """The inverted hull: back faces (GL winding, counter-clockwise front) in the ink's color
    pushed out by ``sil.push`` framebuffer px, depth-tested ``<=``, no depth written."""
    program = t.programs["silhouette_hull"]
    write_matrix(program, "u_view", t.view.view)
    write_matrix(program, "u_proj", t.view.proj)
    uniform(program, "u_viewport").value = (float(t.size[0]), float(t.size[1]))
    uniform(program, "u_offset").value = sil.push
    uniform(program, "u_color").value = sil.ink.rgba
    with t.state(GLState(depth_func="<=", depth_write=False, blend=True, cull="front")):
        t.gpu.smooth_vao(program, prepared.features.vertex_normals).render(moderngl.TRIANGLES)

"""Smooth contours: zero sets of a scalar interpolated across faces (Hertzmann & Zorin 2000).

A scalar ``g`` given at the vertices is taken as linear over each triangle. Its zero set is
then one straight segment per face whose corners change sign, between the two zero
crossings on the face's edges: on edge (a, b) at ``t = g_a / (g_a - g_b)``. A crossing is a
point of its edge, shared by the edge's faces, so the segments chain across faces into
curves. Zero counts as positive, so every face has 0 or 2 crossing edges (the sign changes
around a triangle are even) and no segment degenerates.

- ``silhouette.method = smooth``: ``g = n · (eye - p)`` with the smooth vertex normals
  (``n · forward`` negated under orthographic), the interpolated contour of "Illustrating
  smooth surfaces".
- ``lines.light_contour``: ``g = n · l``, the shadow terminator.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from renderer.camera import View
from renderer.features import MeshFeatures
from renderer.segments import Segments
from renderer.types import Edges, Faces, Points


def face_edges(faces: Faces, edges: Edges, n_vertices: int) -> NDArray[np.int32]:
    """(f, 3) int32: per face, the rows of ``edges`` (sorted lexicographically, rows v0 < v1)
    of its sides (v0, v1), (v1, v2), (v2, v0)."""
    a, b = faces.ravel(), faces[:, [1, 2, 0]].ravel()
    key = np.minimum(a, b).astype(np.int64) * n_vertices + np.maximum(a, b)
    keys = edges[:, 0].astype(np.int64) * n_vertices + edges[:, 1]
    rows = np.searchsorted(keys, key).astype(np.int32).reshape(-1, 3)
    return rows


def zero_set(vertices: Points, features: MeshFeatures, sides: NDArray[np.int32],
             g: NDArray[np.float64], faces: Faces | None = None) -> Segments:
    """The zero set of ``g`` (n,) per vertex, linear over each face.

    ``sides``: :func:`face_edges` of the mesh; ``faces``: its (f, 3) faces (without them,
    the crossed faces are found from the edges, slower). Returns one segment per crossed
    face, its points on the crossed edges (one point per edge, in edge order, shared by the
    faces on it), ``faces`` the crossed face and ``-1``.
    """
    e = features.edges
    positive = g >= 0
    if faces is None:
        faces = _corners(sides, e)
    # side k of a face runs from corner k to corner k + 1: crossed where their signs differ
    s0, s1, s2 = (np.take(positive, faces[:, k]) for k in range(3))
    h0, h1 = s0 != s1, s1 != s2
    face = np.flatnonzero(h0 | h1)  # the sign changes around a triangle are 0 or 2
    # the two crossed sides of each crossed face, in side order: (0, 1), (0, 2) or (1, 2)
    first = np.where(h0[face], 0, 1)
    second = np.where(s2[face] != s0[face], 2, 1)
    ends = np.stack([sides[face, first], sides[face, second]], axis=1)
    # every crossed edge lies on a crossed face: the crossed edges are those faces' sides
    crossing, seg = np.unique(ends, return_inverse=True)
    g0, g1 = g[e[crossing, 0]], g[e[crossing, 1]]
    t = (g0 / (g0 - g1))[:, None]  # g0 != g1 where signs differ
    a, b = vertices[e[crossing, 0]].astype(np.float64), vertices[e[crossing, 1]].astype(np.float64)
    points = (a + (b - a) * t).astype(np.float32)
    pairs = np.stack([face, np.full(len(face), -1)], axis=1).astype(np.int32)
    return Segments(points, seg.reshape(-1, 2).astype(np.int32), pairs)


def _corners(sides: NDArray[np.int32], edges: Edges) -> Faces:
    """(f, 3) int32 faces from their sides: corner k + 1 is the vertex sides k and k + 1
    share."""
    rows = [edges[sides[:, k]] for k in range(3)]
    out = np.empty((len(sides), 3), dtype=np.int32)
    for k in range(3):
        (a, b), (c, d) = rows[k - 1].T, rows[k].T
        out[:, k] = np.where((a == c) | (a == d), a, b)
    return out


def view_scalar(vertices: Points, normals: NDArray[np.float32], view: View) -> NDArray[np.float64]:
    """(n,) float64 ``n · (eye - p)`` per vertex (``-n · forward`` under orthographic):
    positive where the smooth surface faces the eye."""
    n = normals.astype(np.float64)
    if view.orthographic:
        g: NDArray[np.float64] = -(n @ view.forward.astype(np.float64))
        return g
    toward = view.eye[None, :].astype(np.float64) - vertices.astype(np.float64)
    g = np.einsum("ij,ij->i", n, toward)
    return g


def smooth_contour(vertices: Points, features: MeshFeatures, sides: NDArray[np.int32], view: View,
                   pull: float, faces: Faces | None = None) -> Segments:
    """The interpolated contour ``n · v = 0`` of the mesh seen through ``view``, its points
    moved ``pull`` mesh units toward the eye along their eye rays (:func:`toward_eye`).

    The zero set lies on faces that turn away, up to a face or so behind the polygonal rim
    that hides them: pulled forward by about an edge length it passes the depth tests of
    both pipelines (PNG depth buffer, SVG item buffer) where the rim alone hides it, and is
    still hidden by any surface farther in front. Each point projects to the same pixel.
    """
    contour = zero_set(vertices, features, sides, view_scalar(vertices, features.vertex_normals, view), faces)
    return Segments(toward_eye(contour.points, view, pull), contour.edges, contour.faces)


def toward_eye(points: Points, view: View, distance: float) -> Points:
    """(n, 3) float32 ``points`` moved ``distance`` toward the eye along their eye rays (along
    ``-forward`` under orthographic): the same pixels, nearer."""
    p = points.astype(np.float64)
    if view.orthographic:
        toward = np.broadcast_to(-view.forward.astype(np.float64), p.shape)
    else:
        toward = view.eye[None, :] - p
        toward = toward / np.maximum(np.linalg.norm(toward, axis=1, keepdims=True), 1e-30)
    moved: Points = (p + distance * toward).astype(np.float32)
    return moved


def light_contour(vertices: Points, features: MeshFeatures, sides: NDArray[np.int32],
                  light: NDArray[np.float64], faces: Faces | None = None) -> Segments:
    """The interpolated terminator ``n · l = 0`` for the unit direction ``light`` (3,) toward
    the light, in mesh coordinates. It lies on the surface, so it is not pulled."""
    return zero_set(vertices, features, sides, features.vertex_normals.astype(np.float64) @ light, faces)

"""View-dependent edge tests in object space."""

from __future__ import annotations

import numpy as np

from renderer.camera import View, view_cosines
from renderer.features import MeshFeatures
from renderer.types import Edges, Points


def front_facing(features: MeshFeatures, centroids: Points, view: View) -> np.ndarray:
    """(f,) bool: faces whose normal points toward the eye (:func:`view_cosines` > 0 at the
    face centroids)."""
    normals = features.face_normals
    if view.orthographic:
        facing: np.ndarray = view_cosines(view, normals, centroids) > 0
        return facing
    # The sign of n . (eye - c) / |eye - c| is that of d = n . eye - n . c, in float32 within
    # ~1e-6 S of exact (S = |eye| + the farthest centroid): no per-face square root, division
    # or float64 copy. Faces with |d| within 1e-5 S of 0 (the few nearly edge-on) take
    # view_cosines itself, so the result is its own.
    eye = view.eye.astype(np.float32)
    d = normals @ eye - np.einsum("ij,ij->i", normals, centroids)
    scale = float(np.linalg.norm(view.eye)) + float(np.abs(centroids).max(initial=0.0)) * 3**0.5
    unsure = np.flatnonzero(np.abs(d) <= 1e-5 * scale)
    facing = d > 0
    facing[unsure] = view_cosines(view, normals[unsure], centroids[unsure]) > 0
    return facing


def silhouette_edges(
    features: MeshFeatures, centroids: Points, view: View,
    manifold: tuple[Edges, np.ndarray] | None = None,
) -> Edges:
    """Manifold edges between one front- and one back-facing face.

    ``manifold``: the manifold edges (k, 2) and their two faces (k, 2), when the caller
    keeps them (PreparedMesh does), so a frame does not select them again.

    Returns
    -------
    (k, 2) int32, rows sorted.
    """
    if manifold is None:
        mask = features.edge_face_count == 2
        manifold = (features.edges[mask], features.edge_faces[mask])
    edges, faces = manifold
    facing = front_facing(features, centroids, view)
    sil: Edges = edges[facing[faces[:, 0]] != facing[faces[:, 1]]]
    return sil

"""View-dependent edge tests in object space."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from renderer.camera import View, view_cosines
from renderer.features import MeshFeatures
from renderer.types import Edges, Mask, Points

_UNSURE = 1e-5  # |d| within this × the scene's reach: the face is tested by view_cosines


@dataclass(frozen=True, eq=False)
class FacingTest:
    """What :func:`front_facing` and :func:`silhouette_edges` need that no view changes,
    laid out for a fast per-frame test (one per mesh, kept by ``PreparedMesh``).

    Attributes
    ----------
    normals : (3, f) float32
        Face normals, one contiguous row per component.
    offsets : (f,) float32
        ``n · c``: each face normal dotted with its centroid.
    reach : float
        ``sqrt(3) × max |c|`` over the centroid coordinates (bounds ``|c|``).
    edges : (k,) int64
        The manifold edges, each row (v0, v1) of two int32 viewed as one int64.
    face0, face1 : (k,) int32
        Their two faces, contiguous.
    """

    normals: NDArray[np.float32]
    offsets: NDArray[np.float32]
    reach: float
    edges: NDArray[np.int64]
    face0: NDArray[np.int32]
    face1: NDArray[np.int32]

    @staticmethod
    def of(features: MeshFeatures, centroids: Points, manifold: tuple[Edges, np.ndarray]) -> FacingTest:
        """From the mesh's features, (f, 3) float32 face centroids and its manifold edges
        (k, 2) with their two faces (k, 2)."""
        normals = features.face_normals
        edges, faces = manifold
        return FacingTest(
            normals=np.ascontiguousarray(normals.T),
            offsets=np.einsum("ij,ij->i", normals, centroids),
            reach=float(np.abs(centroids).max(initial=0.0)) * 3**0.5,
            edges=np.ascontiguousarray(edges, dtype=np.int32).view(np.int64).reshape(-1),
            face0=np.ascontiguousarray(faces[:, 0], dtype=np.int32),
            face1=np.ascontiguousarray(faces[:, 1], dtype=np.int32),
        )


def front_facing(features: MeshFeatures, centroids: Points, view: View,
                 test: FacingTest | None = None) -> Mask:
    """(f,) bool: faces whose normal points toward the eye (:func:`view_cosines` > 0 at the
    face centroids). ``test``: the mesh's :class:`FacingTest` when the caller keeps one."""
    normals = features.face_normals
    if view.orthographic:
        facing: Mask = view_cosines(view, normals, centroids) > 0
        return facing
    if test is None:
        test = FacingTest.of(features, centroids, (np.zeros((0, 2), np.int32), np.zeros((0, 2), np.int32)))
    # The sign of n . (eye - c) / |eye - c| is that of d = n . eye - n . c, in float32 within
    # ~1e-6 S of exact (S = |eye| + the farthest centroid): no per-face square root, division
    # or float64 copy. Faces with |d| within 1e-5 S of 0 (the few nearly edge-on) take
    # view_cosines itself, so the result is its own: any d this accurate gives the same mask.
    eye = view.eye.astype(np.float32)
    nx, ny, nz = test.normals
    d = nx * eye[0]
    d += ny * eye[1]
    d += nz * eye[2]
    d -= test.offsets
    scale = float(np.linalg.norm(view.eye)) + test.reach
    unsure = np.flatnonzero(np.abs(d) <= _UNSURE * scale)
    facing = d > 0
    facing[unsure] = view_cosines(view, normals[unsure], centroids[unsure]) > 0
    return facing


def silhouette_edges(
    features: MeshFeatures, centroids: Points, view: View,
    manifold: tuple[Edges, np.ndarray] | None = None, test: FacingTest | None = None,
) -> Edges:
    """Manifold edges between one front- and one back-facing face.

    ``manifold``: the manifold edges (k, 2) and their two faces (k, 2), when the caller
    keeps them (PreparedMesh does), so a frame does not select them again; ``test``: the
    mesh's :class:`FacingTest` (PreparedMesh keeps one), which makes both unneeded.

    Returns
    -------
    (k, 2) int32, rows sorted, in the order of the manifold edges.
    """
    if test is None:
        if manifold is None:
            mask = features.edge_face_count == 2
            manifold = (features.edges[mask], features.edge_faces[mask])
        test = FacingTest.of(features, centroids, manifold)
    facing = front_facing(features, centroids, view, test)
    # 1-D gathers from contiguous columns; the chosen rows taken as int64 (one gather)
    sil = np.flatnonzero(np.take(facing, test.face0) != np.take(facing, test.face1))
    edges: Edges = np.take(test.edges, sil).view(np.int32).reshape(-1, 2)
    return edges

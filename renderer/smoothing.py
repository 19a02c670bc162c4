"""Shading-normal smoothing for scans (``fill.smoothing``): vertex normals diffused over the
one-ring, computed once per mesh and level (:meth:`PreparedMesh.shading_normals`)."""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix, identity  # type: ignore[import-untyped]

from renderer.features import MeshFeatures
from renderer.types import Faces, Normals


def diffuse_normals(features: MeshFeatures, faces: Faces, iterations: int) -> Normals:
    """(n, 3) float32 unit vertex normals after ``iterations`` steps of area-weighted
    diffusion over the one-ring: ``n_i <- normalize(sum over j in ring(i) + i of A_j n_j)``,
    ``A_j`` the area around vertex j (a third of its faces' areas).

    Shading-normal smoothing for scans: each step averages a vertex's normal with its
    neighbours', so bumps smaller than a few edge lengths stop breaking the toon bands. The
    geometry (and every line found from it) is untouched.
    """
    normals = features.vertex_normals.astype(np.float64)
    if iterations <= 0:
        return features.vertex_normals
    n, e = len(normals), features.edges
    ring = coo_matrix((np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])),
                      shape=(n, n)).tocsr() + identity(n, format="csr")
    # the area around each vertex: a third of each face on it
    area = np.bincount(faces.ravel(), np.repeat(features.face_areas.astype(np.float64) / 3, 3), minlength=n)[:, None]
    for _ in range(iterations):  # iterations, not faces: each step is one sparse product
        normals = np.asarray(ring @ (area * normals))
        normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-30)
    out: Normals = normals.astype(np.float32)
    return out

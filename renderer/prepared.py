"""A mesh made ready to render: parsed, its features computed, cached by content hash."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from renderer.features import MeshFeatures, compute_features
from renderer.mesh import Mesh
from renderer.types import Edges, Points

@dataclass(frozen=True, eq=False)
class PreparedMesh:
    """Everything per mesh that no request changes."""

    mesh: Mesh
    features: MeshFeatures
    centroids: Points  # (f, 3) float32 face centroids, for per-face view vectors
    center: np.ndarray  # (3,) float64 bounding-sphere center
    radius: float
    manifold: tuple[Edges, np.ndarray]  # manifold edges (k, 2) and their two faces (k, 2)

    @staticmethod
    def build(mesh: Mesh) -> PreparedMesh:
        center, radius = mesh.bounding_sphere()
        centroids = mesh.vertices[mesh.faces].mean(axis=1).astype(np.float32)
        features = compute_features(mesh)
        mask = features.edge_face_count == 2
        manifold = (features.edges[mask], features.edge_faces[mask])
        return PreparedMesh(mesh, features, centroids, center, radius, manifold)


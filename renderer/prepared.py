"""A mesh made ready to render: parsed, its features computed, cached by content hash."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Generic, TypeVar

import numpy as np

from renderer.features import MeshFeatures, compute_features
from renderer.mesh import Mesh
from renderer.types import Edges, Points

K = TypeVar("K")
V = TypeVar("V")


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


@dataclass
class LRU(Generic[K, V]):
    """A bounded map that forgets the least recently used entry; counts hits and misses."""

    capacity: int
    on_evict: Callable[[V], None] | None = None
    hits: int = 0
    misses: int = 0
    _items: OrderedDict[K, V] = field(default_factory=OrderedDict)

    def get_or_make(self, key: K, make: Callable[[], V]) -> V:
        if key in self._items:
            self.hits += 1
            self._items.move_to_end(key)
            return self._items[key]
        self.misses += 1
        value = make()
        self._items[key] = value
        while len(self._items) > self.capacity:
            _, old = self._items.popitem(last=False)
            if self.on_evict is not None:
                self.on_evict(old)
        return value

    def keys(self) -> list[K]:
        """Keys, least recently used first."""
        return list(self._items)

    def __contains__(self, key: object) -> bool:
        return key in self._items

    def __len__(self) -> int:
        return len(self._items)

    def pop(self, key: K) -> V | None:
        value = self._items.pop(key, None)
        if value is not None and self.on_evict is not None:
            self.on_evict(value)
        return value

    def clear(self) -> None:
        while self._items:
            _, old = self._items.popitem(last=False)
            if self.on_evict is not None:
                self.on_evict(old)

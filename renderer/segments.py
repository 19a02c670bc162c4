"""Line segments with endpoints of their own: curves that cross faces rather than follow
mesh edges (smooth contours, light contours, intersection lines)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from renderer.types import Edges, Points


@dataclass(frozen=True, eq=False)
class Segments:
    """Segments over points of their own.

    Attributes
    ----------
    points : (n, 3) float32
        Endpoint positions, mesh units. Segments that meet share a point, so they chain.
    edges : (k, 2) int32
        Point ids of each segment.
    faces : (k, 2) int32
        The faces each segment lies on (its own faces for visibility), ``-1`` for none.
    """

    points: Points
    edges: Edges
    faces: NDArray[np.int32]

    @staticmethod
    def empty() -> Segments:
        return Segments(np.zeros((0, 3), np.float32), np.zeros((0, 2), np.int32), np.zeros((0, 2), np.int32))

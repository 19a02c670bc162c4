"""Per-triangle vectors that loading and features both need."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from renderer.types import Points


def edge_cross(vertices: Points, faces: NDArray[np.integer]) -> NDArray[np.float64]:
    """(f, 3) float64 ``(b - a) x (c - a)`` of each triangle ``(a, b, c)``: normal times
    twice the area.

    The same products and differences as ``np.cross`` of the float64 edges (so the same
    bits), computed on contiguous columns: no (f, 3, 3) corner array, no strided arithmetic,
    several times faster on millions of faces.
    """
    # contiguous columns throughout: strided (f, 3) column arithmetic is several times slower
    columns = [np.ascontiguousarray(vertices[:, i]) for i in range(3)]
    corner = [[np.take(c, faces[:, k]).astype(np.float64) for c in columns] for k in range(3)]
    e1 = [b - a for a, b in zip(corner[0], corner[1], strict=True)]
    e2 = [c - a for a, c in zip(corner[0], corner[2], strict=True)]
    out: NDArray[np.float64] = np.empty((len(faces), 3))
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        out[:, i] = e1[j] * e2[k] - e1[k] * e2[j]
    return out

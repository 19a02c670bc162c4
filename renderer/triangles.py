"""Per-triangle vectors that loading and features both need."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from renderer.types import Points

BLOCK = 1 << 17  # faces per block of the per-face passes: temporaries stay small and reused


def edge_cross(vertices: Points, faces: NDArray[np.integer]) -> NDArray[np.float64]:
    """(f, 3) float64 ``(b - a) x (c - a)`` of each triangle ``(a, b, c)``: normal times
    twice the area.

    The same products and differences as ``np.cross`` of the float64 edges (so the same
    bits), computed on contiguous float64 columns in blocks of ``BLOCK`` faces: no (f, 3, 3)
    corner array, no strided arithmetic, and no temporaries of the mesh's size (on a
    many-million-face mesh, fresh memory costs more than the arithmetic).
    """
    columns = _columns(vertices)
    out: NDArray[np.float64] = np.empty((len(faces), 3))
    for start in range(0, len(faces), BLOCK):
        _cross_block(columns, faces[start:start + BLOCK], out[start:start + BLOCK])
    return out


def twice_areas(vertices: Points, faces: NDArray[np.integer]) -> NDArray[np.float64]:
    """(f,) float64 ``|edge_cross|`` (twice each triangle's area), the bits of
    ``np.linalg.norm(edge_cross(vertices, faces), axis=1)``, without the (f, 3) array."""
    columns = _columns(vertices)
    out: NDArray[np.float64] = np.empty(len(faces))
    part = np.empty((BLOCK, 3))
    for start in range(0, len(faces), BLOCK):
        block = faces[start:start + BLOCK]
        cross = part[:len(block)]
        _cross_block(columns, block, cross)
        out[start:start + BLOCK] = np.linalg.norm(cross, axis=1)
    return out


def row_norms(rows: NDArray[np.float64]) -> NDArray[np.float64]:
    """(f,) float64 ``np.linalg.norm(rows, axis=1)`` of (f, 3) ``rows``, the same bits, in
    blocks of ``BLOCK`` rows."""
    out: NDArray[np.float64] = np.empty(len(rows))
    for start in range(0, len(rows), BLOCK):
        out[start:start + BLOCK] = np.linalg.norm(rows[start:start + BLOCK], axis=1)
    return out


def _columns(vertices: Points) -> list[NDArray[np.float64]]:
    """The x, y, z columns of ``vertices`` as contiguous float64 (float32 -> 64 is exact)."""
    return [vertices[:, i].astype(np.float64) for i in range(3)]


def _cross_block(columns: list[NDArray[np.float64]], block: NDArray[np.integer],
                 out: NDArray[np.float64]) -> None:
    """``out`` (b, 3) = the cross products of the (b, 3) faces ``block``, np.cross's bits."""
    corner = [[np.take(c, np.ascontiguousarray(block[:, k])) for c in columns] for k in range(3)]
    e1 = [b - a for a, b in zip(corner[0], corner[1], strict=True)]
    e2 = [c - a for a, c in zip(corner[0], corner[2], strict=True)]
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        out[:, i] = e1[j] * e2[k] - e1[k] * e2[j]

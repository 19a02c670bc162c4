"""Independent checks on rendered images: masks, outlines, projected edges."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

Image = NDArray[np.uint8]


def cube_edges() -> list[tuple[int, int, list[int]]]:
    """The 12 box edges of ``meshgen``'s cube as (corner a, corner b, [the two quads on it])."""
    from meshgen import CUBE_QUADS

    edges: dict[tuple[int, int], list[int]] = {}
    for q, quad in enumerate(CUBE_QUADS):
        for i in range(4):
            a, b = sorted((int(quad[i]), int(quad[(i + 1) % 4])))
            edges.setdefault((a, b), []).append(q)
    return [(a, b, qs) for (a, b), qs in edges.items()]


def mvp(provenance: dict[str, Any]) -> NDArray[np.float64]:
    return np.array(provenance["projection"]) @ np.array(provenance["view"])


def project(provenance: dict[str, Any], points: NDArray[np.float64], width: int, height: int) -> NDArray[np.float64]:
    """(n, 3) mesh points -> (n, 2) pixel (x, y), row 0 at the top, from the PNG's matrices."""
    homo = np.hstack([points, np.ones((len(points), 1))]) @ mvp(provenance).T
    ndc = homo[:, :2] / homo[:, 3:4]
    return np.stack([(ndc[:, 0] + 1) / 2 * width, (1 - ndc[:, 1]) / 2 * height], axis=1)


def dark(image: Image, threshold: int = 80) -> NDArray[np.bool_]:
    """Pixels of a line drawn in black over lighter colors."""
    return image[..., :3].max(axis=-1) < threshold


def outline(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """Mask pixels with a 4-neighbour outside the mask."""
    padded = np.pad(mask, 1)
    inner = padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2] & padded[1:-1, 2:]
    return mask & ~inner


def dilate(mask: NDArray[np.bool_], r: int) -> NDArray[np.bool_]:
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
    return out


def samples_along(a: NDArray[np.float64], b: NDArray[np.float64], n: int = 40, trim: float = 0.12) -> NDArray[np.int64]:
    """(n, 2) integer pixel (x, y) along a..b, away from both ends by ``trim`` of its length."""
    t = np.linspace(trim, 1 - trim, n)[:, None]
    return np.floor(a + (b - a) * t).astype(np.int64)

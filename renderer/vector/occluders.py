"""Candidate occluders of projected edges, and the exact part of an edge each one hides.

The item buffer names the nearest face at each pixel; the faces it shows around an edge
(and, where it resolves the faces, their neighbours and the faces around the edge's
vertices) are the candidates. Per (edge, candidate) pair the hidden part is an interval of
the edge's parameter t, found exactly (:func:`occluded_intervals`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from renderer.types import Edges
from renderer.vector.distinct import distinct
from renderer.vector.intervals import clip_linear
from renderer.vector.screen import Screen

DEPTH_EPS = 1e-5  # NDC depth: equal within rounding
COVER_EPS = 1e-6  # barycentric: a triangle covers points this far inside its edges (an edge on an
# occluder's border, as coincident outlines are, stays visible; gaps at shared borders close)

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]


def gather(
    items: NDArray[np.uint32], scale: int, a: Floats, b: Floats, length: Floats, lo: Floats, hi: Floats,
    step: float,
) -> tuple[Ints, Floats, Ints, Ints]:
    """Samples every ``step`` output pixels along each edge's part in the frame (cell
    centres): their edge (s,), parameter t (s,), the face seen at their pixel (s,), -1 for
    the background, and the faces seen in the 3x3 buffer pixels around them (s, 9), as
    :func:`items_around`."""
    cells = np.maximum(1, np.ceil(length * (hi - lo) / step)).astype(np.int64)
    edge = np.repeat(np.arange(len(a)), cells)
    cell = np.arange(len(edge)) - np.repeat(np.cumsum(cells) - cells, cells)
    t = lo[edge] + (hi - lo)[edge] * (cell + 0.5) / cells[edge]
    px, py = _pixel(items, a[edge] + (b - a)[edge] * t[:, None], scale)
    return edge, t, _seen(items, py, px) - 1, _around(items, px, py)


def _pixel(items: NDArray[np.uint32], pos: Floats, scale: int) -> tuple[Ints, Ints]:
    h, w = items.shape
    px = np.clip(np.floor(pos[:, 0] * scale).astype(np.int64), 0, w - 1)
    py = np.clip(np.floor(pos[:, 1] * scale).astype(np.int64), 0, h - 1)
    return px, py


def items_around(items: NDArray[np.uint32], edge: Ints, t: Floats, a: Floats, b: Floats, scale: int) -> Ints:
    """(s, 9) int64: the faces seen in the 3x3 buffer pixels around each sample ``t`` on
    ``edge`` (s,), -1 for the background."""
    px, py = _pixel(items, a[edge] + (b - a)[edge] * t[:, None], scale)
    return _around(items, px, py)


def _around(items: NDArray[np.uint32], px: Ints, py: Ints) -> Ints:
    h, w = items.shape
    ys = np.clip(py[:, None] + np.repeat(np.arange(-1, 2), 3), 0, h - 1)
    xs = np.clip(px[:, None] + np.tile(np.arange(-1, 2), 3), 0, w - 1)
    return _seen(items, ys, xs) - 1


def _seen(items: NDArray[np.uint32], ys: Ints, xs: Ints) -> Ints:
    """``items[ys, xs]`` as int64: one flat gather where the buffer is C-contiguous (the
    item buffer is), faster than numpy's two-index fancy indexing."""
    if not items.flags.c_contiguous:
        seen: Ints = items[ys, xs].astype(np.int64)
        return seen
    flat = ys * items.shape[1]
    flat += xs
    out: Ints = np.take(items.reshape(-1), flat).astype(np.int64)
    return out


def vertex_rings(screen: Screen, edges: Edges) -> tuple[Ints, Ints]:
    """(edge row, face) pairs: every face touching either vertex of each edge."""
    mark = np.zeros(len(screen.points), bool)
    mark[edges.ravel()] = True
    seen = np.take(mark, screen.faces)  # (f, 3): or-ing the columns is ~5x faster than any(axis=1)
    touching = np.flatnonzero(seen[:, 0] | seen[:, 1] | seen[:, 2])
    corners = screen.faces[touching]
    at = mark[corners]
    vertex = corners[at].astype(np.int64)
    face = np.repeat(touching, 3)[at.ravel()].astype(np.int64)
    order = np.argsort(vertex, kind="stable")
    vertex, face = vertex[order], face[order]
    ends = edges.ravel().astype(np.int64)
    first = np.searchsorted(vertex, ends)
    count = np.searchsorted(vertex, ends, side="right") - first
    owner = np.repeat(np.arange(len(ends)) // 2, count)
    offset = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    return owner, face[np.repeat(first, count) + offset]


def unique_pairs(edge: Ints, face: Ints, mine: Ints, n_faces: int) -> tuple[Ints, Ints]:
    """The distinct (edge, face) pairs, background and the edge's own faces left out."""
    keep = face >= 0
    keep &= face != np.take(mine[:, 0], edge)
    keep &= face != np.take(mine[:, 1], edge)
    key = distinct(edge[keep] * n_faces + face[keep])
    pair_edge, pair_face = np.divmod(key, n_faces)
    return pair_edge, pair_face


def occluded_intervals(
    screen: Screen, edge: Ints, face: Ints, a: Floats, b: Floats, lo: Floats, hi: Floats,
) -> tuple[Floats, Floats, Floats, Floats]:
    """Per (edge, face) pair (m,): the interval of t in ``[lo, hi]`` where the face's
    projected triangle covers ``a + t (b - a)`` (barycentrics ``>= COVER_EPS``), and the
    part of it where the face is nearer than the edge by more than ``DEPTH_EPS`` (empty:
    ``lo > hi``).

    On the segment a barycentric ``w_i = cross(q - p, P(t) - p) / area`` (edge ``p -> q``
    opposite corner ``i``) is affine in t, and so is the face's NDC depth ``sum w_i z_i``
    (NDC depth is affine in screen space); edge-on faces cover nothing.
    """
    # one contiguous column per corner coordinate (x_k, y_k, z_k of corner k): the arithmetic
    # below runs over contiguous arrays, not strided views of an (m, 3, 3) gather
    corner = screen.faces[face]
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = (
        [np.take(screen.points[:, j], corner[:, k]) for j in range(3)] for k in range(3))
    pa, d = a[edge], (b - a)[edge]
    pax, pay, paz = (np.ascontiguousarray(pa[:, j]) for j in range(3))
    dx, dy, dz = (np.ascontiguousarray(d[:, j]) for j in range(3))
    area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0)
    ok = np.abs(area) > 1e-9
    inv = 1.0 / np.where(ok, area, 1.0)
    c_lo, c_hi = np.where(ok, lo[edge], np.inf), hi[edge]
    z_alpha, z_beta = np.zeros(len(edge)), np.zeros(len(edge))
    for px, py, qx, qy, z in ((x1, y1, x2, y2, z0), (x2, y2, x0, y0, z1), (x0, y0, x1, y1, z2)):
        ex, ey = qx - px, qy - py
        alpha = (ex * (pay - py) - ey * (pax - px)) * inv
        beta = (ex * dy - ey * dx) * inv
        c_lo, c_hi = clip_linear(c_lo, c_hi, alpha - COVER_EPS, beta)
        z_alpha += alpha * z
        z_beta += beta * z
    # nearer: (edge depth) - (face depth) - DEPTH_EPS > 0, affine in t
    n_lo, n_hi = clip_linear(c_lo, c_hi, paz - z_alpha - DEPTH_EPS, dz - z_beta)
    return c_lo, c_hi, n_lo, n_hi


def not_nearer(
    screen: Screen, face: Ints, pos: Floats, pixel: float, slack: Floats
) -> NDArray[np.bool_]:
    """(m,) bool: the plane of ``face`` at ``pos`` (x, y) is not nearer than ``pos`` (z),
    within the plane's slope over one ``pixel`` plus ``slack`` (m,) (NDC depth).

    The plane through the projected corners ``a, b, c`` (x, y, NDC z) has normal
    ``n = (b - a) × (c - a)``; ``z(x, y) = a_z - (n_x (x - a_x) + n_y (y - a_y)) / n_z`` and
    its slope is ``|(n_x, n_y)| / |n_z|`` per pixel. Edge-on faces (n_z ≈ 0) hide nothing.
    """
    tri = screen.points[screen.faces[face]]
    a = tri[:, 0]
    n = np.cross(tri[:, 1] - a, tri[:, 2] - a)
    flat = np.abs(n[:, 2]) > 1e-12
    nz = np.where(flat, n[:, 2], 1.0)
    z = a[:, 2] - (n[:, 0] * (pos[:, 0] - a[:, 0]) + n[:, 1] * (pos[:, 1] - a[:, 1])) / nz
    slope = np.hypot(n[:, 0], n[:, 1]) / np.abs(nz)
    return ~flat | (z >= pos[:, 2] - slope * pixel - slack - DEPTH_EPS)


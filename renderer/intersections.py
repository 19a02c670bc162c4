"""Intersection lines: where the mesh's surfaces cross (two parts, or a surface through
itself), as segments from triangle–triangle tests; computed once per mesh.

1. Patches (the spatial index): triangles grouped by the grid cell of their centroid (side
   ``CELL_FACTOR`` × the median triangle box extent), each cell's triangles split into
   pieces connected across shared edges. Each patch has a bounding box and a normal cone
   (mean normal, largest angle to it).
2. Candidate patch pairs: patches whose boxes overlap, found by listing each patch in every
   grid cell its box overlaps (each pair kept only in the cell of its overlap's low corner,
   so it is found once).
3. Normal-cone culling (Volino & Thalmann 1994): a connected patch whose normals lie within
   ``CONE_DEG`` of one direction is a small height field and cannot cross itself; two
   patches at most two steps apart across shared edges (so connected through at most one
   patch between) whose union cone is that narrow are taken not to cross each other. These
   are skipped, so a mesh that crosses nowhere tests almost no triangle pairs. (The contour
   half of their test is left out: patches are a few triangles across, too small to wind
   around themselves.)
4. The triangle pairs of the remaining patch pairs, less pairs sharing an edge (neighbours
   meet there, they do not cross) and disjoint boxes, go to Möller's (1997) interval test: each
   triangle meets the other's plane in a segment on the planes' common line ``L``
   (direction ``d = n_a × n_b``); the overlap of the two segments' parameter intervals on
   ``L`` is the intersection. Coplanar pairs (touching sheets) draw nothing, nor overlaps
   shorter than ``LENGTH_EPS`` of the mesh's size (triangles sharing a vertex meet there).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]

from renderer.segments import Segments
from renderer.types import Faces, Points

CELL_FACTOR = 4.0  # patch cell side, in median triangle box extents
CONE_DEG = 60.0  # patches (and edge-adjacent pairs) with normals this close cannot cross
MAX_CELLS_PER_AXIS = 1024  # the grid stays within 1024³ cells (big, sparse meshes)
PLANE_EPS = 1e-9  # relative: signed distances this small (× the mesh's size) count as 0
LENGTH_EPS = 1e-7  # relative: shorter overlaps (× the mesh's size) are a shared point

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]


def intersection_segments(vertices: Points, faces: Faces, face_normals: NDArray[np.float32],
                          edge_faces: NDArray[np.int32]) -> Segments:
    """The crossing curves of ``faces`` (f, 3) over ``vertices`` (n, 3), as segments whose
    ``faces`` are the two crossing triangles. ``face_normals`` (f, 3) unit and
    ``edge_faces`` (m, 2) (``-1`` where none) come from the mesh's features. Segments are not
    welded: the ends of the pieces of one curve coincide up to rounding (the SVG chaining
    snaps them)."""
    if len(faces) < 2:
        return Segments.empty()
    c0, c1, c2 = (vertices[faces[:, k]] for k in range(3))  # corner arrays: reductions over a
    lo = np.minimum(np.minimum(c0, c1), c2)  # length-3 middle axis are several times slower
    hi = np.maximum(np.maximum(c0, c1), c2)
    size = float(np.max(hi.max(axis=0) - lo.min(axis=0)))
    if size <= 0:
        return Segments.empty()
    box = hi - lo
    extent = float(np.median(np.maximum(np.maximum(box[:, 0], box[:, 1]), box[:, 2])))
    cell = max(CELL_FACTOR * extent, size / MAX_CELLS_PER_AXIS, 1e-12)
    origin = lo.min(axis=0)
    patch, n_patches = _patches((c0 + c1 + c2) / 3, origin, cell, edge_faces, len(faces))
    order = np.argsort(patch, kind="stable")
    start = np.searchsorted(patch[order], np.arange(n_patches + 1))
    p_lo = np.minimum.reduceat(lo[order], start[:-1], axis=0)
    p_hi = np.maximum.reduceat(hi[order], start[:-1], axis=0)
    axis, spread = _cones(face_normals[order], start)
    c0 = np.floor((p_lo - origin) / cell).astype(np.int64)
    c1 = np.floor((p_hi - origin) / cell).astype(np.int64)
    pa, pb = _box_pairs(c0, c1, p_lo, p_hi, origin, cell)
    pa, pb = _uncull(pa, pb, axis, spread, patch, edge_faces)
    a, b = _face_pairs(pa, pb, order, start, lo, hi, p_lo, p_hi)
    keep = (np.maximum(lo[a], lo[b]) <= np.minimum(hi[a], hi[b])).all(axis=1)
    a, b = a[keep], b[keep]
    shared = np.zeros(len(a), np.int8)
    fa, fb = faces[a], faces[b]
    for i in range(3):  # nine fixed corner pairings, each vectorised over every pair
        for j in range(3):
            shared += fa[:, i] == fb[:, j]
    a, b = a[shared < 2], b[shared < 2]
    return _intersect(vertices[faces[a]].astype(np.float64), vertices[faces[b]].astype(np.float64), a, b,
                      PLANE_EPS * size, LENGTH_EPS * size)


def _patches(centroids: Floats | Points, origin: Floats, cell: float, edge_faces: NDArray[np.int32],
             n_faces: int) -> tuple[Ints, int]:
    """(f,) patch id per face: the connected pieces (across shared edges) of each cell."""
    c = np.floor((centroids - origin) / cell).astype(np.int64)
    dims = c.max(axis=0) + 1
    key = (c[:, 0] * dims[1] + c[:, 1]) * dims[2] + c[:, 2]
    e = edge_faces[(edge_faces[:, 1] >= 0)]
    e = e[key[e[:, 0]] == key[e[:, 1]]]
    graph = coo_matrix((np.ones(len(e), np.int8), (e[:, 0], e[:, 1])), shape=(n_faces, n_faces))
    n, label = connected_components(graph, directed=False)
    return label.astype(np.int64), int(n)


def _cones(normals: NDArray[np.float32], start: Ints) -> tuple[Floats, Floats]:
    """Per patch (faces sorted by patch, patch ``i`` = ``start[i]:start[i + 1]``): the unit
    mean normal and the largest angle (radians) of a face normal to it (pi where the mean
    vanishes)."""
    sums = np.add.reduceat(normals.astype(np.float64), start[:-1], axis=0)
    norm = np.linalg.norm(sums, axis=1, keepdims=True)
    axis = sums / np.where(norm > 0, norm, 1.0)
    owner = np.repeat(np.arange(len(start) - 1), np.diff(start))
    cos = np.einsum("ij,ij->i", normals, axis[owner])
    spread = np.arccos(np.clip(np.minimum.reduceat(cos, start[:-1]), -1.0, 1.0))
    spread = np.where(norm[:, 0] > 0, spread, np.pi)
    return axis, spread


def _box_pairs(c0: Ints, c1: Ints, lo: Floats, hi: Floats, origin: Floats, cell: float) -> tuple[Ints, Ints]:
    """Pairs (a <= b) of boxes that overlap, each once (a box with itself included)."""
    span = c1 - c0 + 1
    count = span.prod(axis=1)
    box = np.repeat(np.arange(len(c0)), count)
    rank = np.arange(len(box)) - np.repeat(np.cumsum(count) - count, count)
    sy, sz = span[box, 1], span[box, 2]
    cells = c0[box] + np.stack([rank // (sy * sz), (rank // sz) % sy, rank % sz], axis=1)
    dims = c1.max(axis=0) + 1
    key = (cells[:, 0] * dims[1] + cells[:, 1]) * dims[2] + cells[:, 2]
    order = np.argsort(key, kind="stable")
    key, box = key[order], box[order]
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    k = np.diff(np.r_[starts, len(key)])
    after = np.repeat(starts + k, k) - np.arange(len(key))  # itself and the entries after it
    first = np.repeat(np.arange(len(key)), after)
    second = first + (np.arange(int(after.sum())) - np.repeat(np.cumsum(after) - after, after))
    ba, bb = box[first], box[second]
    overlap_lo = np.maximum(lo[ba], lo[bb])
    ok = (overlap_lo <= np.minimum(hi[ba], hi[bb])).all(axis=1)
    home = np.floor((overlap_lo - origin) / cell).astype(np.int64)
    ok &= (home[:, 0] * dims[1] + home[:, 1]) * dims[2] + home[:, 2] == key[first]
    return np.minimum(ba[ok], bb[ok]), np.maximum(ba[ok], bb[ok])


def _uncull(pa: Ints, pb: Ints, axis: Floats, spread: Floats, patch: Ints,
            edge_faces: NDArray[np.int32]) -> tuple[Ints, Ints]:
    """The patch pairs normal-cone culling cannot rule out (module docstring, step 3)."""
    limit = np.radians(CONE_DEG)
    self_pair = pa == pb
    between = np.arccos(np.clip(np.einsum("ij,ij->i", axis[pa], axis[pb]), -1.0, 1.0))
    # the union of cones (axis_a, s_a), (axis_b, s_b) lies in a cone of half-angle
    # max(s_a, s_b, (between + s_a + s_b) / 2)
    union = np.maximum(np.maximum(spread[pa], spread[pb]), (between + spread[pa] + spread[pb]) / 2)
    near = _near_pairs(patch, edge_faces)
    pair_key = pa * (int(patch.max()) + 1) + pb
    touching = near[np.clip(np.searchsorted(near, pair_key), 0, len(near) - 1)] == pair_key
    culled = np.where(self_pair, spread[pa] < limit, touching & (union < limit))
    return pa[~culled], pb[~culled]


def _near_pairs(patch: Ints, edge_faces: NDArray[np.int32]) -> Ints:
    """Sorted keys ``p * n + q`` (p <= q) of patches at most two steps apart across shared
    edges (``n`` patches): together with the one between them, a connected piece."""
    n = int(patch.max()) + 1
    e = edge_faces[edge_faces[:, 1] >= 0]
    q0, q1 = patch[e[:, 0]], patch[e[:, 1]]
    step = coo_matrix((np.ones(len(q0) + n, np.float32), (np.r_[q0, np.arange(n)], np.r_[q1, np.arange(n)])),
                      shape=(n, n)).tocsr()
    step = ((step + step.T) > 0).astype(np.float32)
    two = (step @ step).tocsr()  # symmetric, one entry per (row, col)
    two.sort_indices()
    two = two.tocoo()
    upper = two.row <= two.col
    keys: Ints = two.row[upper].astype(np.int64) * n + two.col[upper]  # row-major: already sorted
    return keys


def _face_pairs(pa: Ints, pb: Ints, order: Ints, start: Ints, lo: Points, hi: Points,
                p_lo: Points, p_hi: Points) -> tuple[Ints, Ints]:
    """Face pairs (a, b) between patches ``pa`` and ``pb`` (a < b within one patch): of
    each patch only the faces whose box meets the other patch's box."""
    a_pair, a_face, a_count = _faces_in_box(pa, pb, order, start, lo, hi, p_lo, p_hi)
    b_pair, b_face, b_count = _faces_in_box(pb, pa, order, start, lo, hi, p_lo, p_hi)
    a_off, b_off = np.cumsum(a_count) - a_count, np.cumsum(b_count) - b_count
    count = a_count * b_count
    pair = np.repeat(np.arange(len(pa)), count)
    rank = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    i, j = rank // b_count[pair], rank % b_count[pair]
    a, b = a_face[a_off[pair] + i], b_face[b_off[pair] + j]
    keep = (pa[pair] != pb[pair]) | (a < b)
    return a[keep], b[keep]


def _faces_in_box(pa: Ints, pb: Ints, order: Ints, start: Ints, lo: Points, hi: Points,
                  p_lo: Points, p_hi: Points) -> tuple[Ints, Ints, Ints]:
    """Per pair, the faces of patch ``pa`` whose boxes meet patch ``pb``'s box: (pair,
    face) rows grouped by pair, and the count per pair."""
    n = np.diff(start)[pa]
    pair = np.repeat(np.arange(len(pa)), n)
    face = order[start[pa[pair]] + np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)]
    ok = ((lo[face] <= p_hi[pb[pair]]) & (hi[face] >= p_lo[pb[pair]])).all(axis=1)
    return pair[ok], face[ok], np.bincount(pair[ok], minlength=len(pa))


def _intersect(ta: Floats, tb: Floats, a: Ints, b: Ints, eps: float, min_length: float) -> Segments:
    """Möller's test on the triangles ``ta``, ``tb`` (p, 3, 3) of faces ``a``, ``b`` (p,);
    one segment per crossing pair."""
    na = np.cross(ta[:, 1] - ta[:, 0], ta[:, 2] - ta[:, 0])
    nb = np.cross(tb[:, 1] - tb[:, 0], tb[:, 2] - tb[:, 0])
    # signed distances (× |n|) of each triangle's corners to the other's plane
    db = np.einsum("pij,pj->pi", tb - ta[:, :1], na)
    da = np.einsum("pij,pj->pi", ta - tb[:, :1], nb)
    tol_a = eps * np.linalg.norm(nb, axis=1, keepdims=True)
    tol_b = eps * np.linalg.norm(na, axis=1, keepdims=True)
    da = np.where(np.abs(da) <= tol_a, 0.0, da)
    db = np.where(np.abs(db) <= tol_b, 0.0, db)
    straddle = _straddles(da) & _straddles(db)
    keep = np.flatnonzero(straddle)
    ta, tb, da, db, na, nb = ta[keep], tb[keep], da[keep], db[keep], na[keep], nb[keep]
    d = np.cross(na, nb)
    pa0, pa1 = _plane_cut(ta, da)
    pb0, pb1 = _plane_cut(tb, db)
    sa = np.stack([np.einsum("ij,ij->i", pa0, d), np.einsum("ij,ij->i", pa1, d)], axis=1)
    sb = np.stack([np.einsum("ij,ij->i", pb0, d), np.einsum("ij,ij->i", pb1, d)], axis=1)
    t0 = np.maximum(sa.min(axis=1), sb.min(axis=1))
    t1 = np.minimum(sa.max(axis=1), sb.max(axis=1))
    dd = np.einsum("ij,ij->i", d, d)
    hit = (t1 - t0 > min_length * np.sqrt(dd)) & (dd > 0)  # t runs |d| per unit of length
    # points on L: from A's cut, moved along d (both cuts lie on L up to rounding)
    base = np.where((sa[:, 0] <= sa[:, 1])[:, None], pa0, pa1)
    s_base = sa.min(axis=1)
    step = d / np.where(dd > 0, dd, 1.0)[:, None]
    p0 = base + (t0 - s_base)[:, None] * step
    p1 = base + (t1 - s_base)[:, None] * step
    h = np.flatnonzero(hit)
    n = len(h)
    points = np.empty((2 * n, 3), np.float32)
    points[0::2], points[1::2] = p0[h], p1[h]
    edges = np.arange(2 * n, dtype=np.int32).reshape(-1, 2)
    pair = keep[h]
    return Segments(points, edges, np.stack([a[pair], b[pair]], axis=1).astype(np.int32))


def _straddles(dist: Floats) -> NDArray[np.bool_]:
    """(p,) bool: corners on both sides of the plane (or on it), not all on it."""
    pos = (dist > 0).any(axis=1)
    neg = (dist < 0).any(axis=1)
    zero = (dist == 0).any(axis=1)
    out: NDArray[np.bool_] = (pos & neg) | (zero & (pos ^ neg))
    return out


def _plane_cut(t: Floats, dist: Floats) -> tuple[Floats, Floats]:
    """The segment where triangles ``t`` (p, 3, 3) meet a plane, from their corners' signed
    distances ``dist`` (p, 3): the two edges from the corner alone on its side (a corner on
    the plane is an end; an edge on it is the segment), cut at ``t = d_i / (d_i - d_j)``."""
    pos, neg = dist > 0, dist < 0
    n_pos, n_neg = pos.sum(axis=1, keepdims=True), neg.sum(axis=1, keepdims=True)
    side = np.select(
        [(n_pos == 1) & (n_neg >= 1), (n_neg == 1) & (n_pos >= 1), n_pos + n_neg == 1],
        [pos, neg, pos | neg],
        dist == 0,  # one corner on the plane, two on one side: it touches there
    )
    apex = np.argmax(side, axis=1)
    rows = np.arange(len(t))
    i, j, k = apex, (apex + 1) % 3, (apex + 2) % 3
    vi, vj, vk = t[rows, i], t[rows, j], t[rows, k]
    di, dj, dk = dist[rows, i], dist[rows, j], dist[rows, k]

    def cut(vp: Floats, vq: Floats, dp: Floats, dq: Floats) -> Floats:
        denom = dp - dq
        s = np.where(denom != 0, dp / np.where(denom != 0, denom, 1.0), 0.0)
        out: Floats = vp + s[:, None] * (vq - vp)
        return out

    return cut(vi, vj, di, dj), cut(vi, vk, di, dk)

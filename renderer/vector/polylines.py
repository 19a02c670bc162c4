"""Runs of edges -> long polylines: chained across shared vertices, simplified, trimmed.

Chaining is a graph walk done with arrays. Every segment gives two darts (directed copies,
``2i`` forward and ``2i + 1`` backward). At a node of degree 2 the dart arriving there is
followed by the other segment's dart leaving it; at junctions darts are paired by angle
(straight on), and unpaired darts end chains.
Cycles are cut before their lowest segment; then Wyllie's pointer jumping (``O(log n)`` array
passes) gives every dart its chain's last dart and its distance to it. Each chain exists
in both directions; the one whose last dart is lower than the reverse of its first dart is
kept (of a cycle: the one starting forward on its lowest segment), so the output depends
only on the segments, in a fixed order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

from renderer.types import Edges
from renderer.vector.distinct import distinct_inverse
from renderer.vector.visibility import Runs

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class Polylines:
    """Many polylines in flat arrays.

    Attributes
    ----------
    points : (N, 3) float64
        Pixel x, pixel y, NDC depth.
    offsets : (p + 1,) int64
        Polyline ``i`` is ``points[offsets[i]:offsets[i + 1]]``, at least 2 points.
    closed : (p,) bool
        Closed loops repeat their first point last.
    """

    points: Floats
    offsets: Ints
    closed: NDArray[np.bool_]

    def __len__(self) -> int:
        return len(self.closed)

    @property
    def sizes(self) -> Ints:
        sizes: Ints = np.diff(self.offsets)
        return sizes

    def owner(self) -> Ints:
        """(N,) int64: the polyline of each point."""
        owner: Ints = np.repeat(np.arange(len(self)), self.sizes)
        return owner

    def mean_depth(self) -> Floats:
        """(p,) float64: mean NDC depth of each polyline's points."""
        sums = np.add.reduceat(self.points[:, 2], self.offsets[:-1]) if len(self) else np.zeros(0)
        mean: Floats = sums / np.maximum(self.sizes, 1)
        return mean

    def take(self, order: Ints) -> Polylines:
        """The polylines ``order`` (p',) int64, in that order."""
        sizes = self.sizes[order]
        offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
        start = np.repeat(self.offsets[:-1][order] - offsets[:-1], sizes)
        return Polylines(self.points[np.arange(offsets[-1]) + start], offsets, self.closed[order])

    @staticmethod
    def empty() -> Polylines:
        return Polylines(np.zeros((0, 3)), np.zeros(1, np.int64), np.zeros(0, bool))

    @staticmethod
    def concat(parts: list[Polylines]) -> Polylines:
        parts = [p for p in parts if len(p)]
        if not parts:
            return Polylines.empty()
        sizes = np.concatenate([p.sizes for p in parts])
        return Polylines(np.vstack([p.points for p in parts]),
                         np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
                         np.concatenate([p.closed for p in parts]))


def run_segments(runs: Runs, edges: Edges, points: Floats) -> tuple[Ints, Floats]:
    """Runs as segments between nodes: whole-edge ends are the mesh vertices (shared), ends
    inside an edge are nodes of their own.

    Returns
    -------
    seg : (r, 2) int64 node ids, nodes : (m, 3) float64 node positions.
    """
    n = len(points)
    e = edges[runs.edge].astype(np.int64)
    a, b = points[e[:, 0]], points[e[:, 1]]
    r = np.arange(len(runs.edge))
    ends = np.stack([np.where(runs.t0 <= 0.0, e[:, 0], n + 2 * r),
                     np.where(runs.t1 >= 1.0, e[:, 1], n + 2 * r + 1)], axis=1)
    pos = np.stack([a + (b - a) * runs.t0[:, None], a + (b - a) * runs.t1[:, None]], axis=1)
    ids, seg = distinct_inverse(ends.ravel())
    nodes = np.empty((len(ids), 3))
    nodes[seg] = pos.reshape(-1, 3)
    return seg.reshape(-1, 2).astype(np.int64), nodes


def _jump_to_end(nxt: Ints, steps: int) -> tuple[Ints, Ints]:
    """Wyllie's list ranking: for ``nxt`` (-1 = end), each dart's last dart and distance."""
    ok = nxt >= 0
    last = np.where(ok, nxt, np.arange(len(nxt)))
    dist = ok.astype(np.int64)
    for _ in range(steps):
        dist = dist + dist[last]
        last = last[last]
    return last, dist


def _junction_pairs(src: Ints, dst: Ints, nodes: Floats) -> tuple[Ints, Ints]:
    """Pairs of darts leaving one node that a chain passes through (in by one, out by the
    other): both at a degree-2 node; at a degree-3 node the two most nearly opposite (a T
    keeps its bar); at degree ``2k`` darts ``r`` and ``r + k`` in angular order (straight on
    through a crossing or a mesh vertex of a wireframe); other odd degrees end chains."""
    order = np.lexsort((np.arctan2(*(nodes[dst] - nodes[src])[:, 1::-1].T), src))
    node = src[order]
    first = np.flatnonzero(np.r_[True, node[1:] != node[:-1]])
    deg = np.diff(np.append(first, len(order)))
    angle = np.arctan2(*(nodes[dst] - nodes[src])[:, 1::-1].T)[order]
    even = np.flatnonzero(deg % 2 == 0)
    k = deg[even] // 2
    start = np.repeat(first[even], k) + (np.arange(k.sum()) - np.repeat(np.cumsum(k) - k, k))
    o1, o2 = order[start], order[start + np.repeat(k, k)]
    three = first[deg == 3]
    # Of the three pairs (0,1), (1,2), (0,2): the one whose directions differ most from π.
    a = angle[three[:, None] + np.arange(3)]
    gap = np.abs(np.pi - np.abs(a[:, [0, 1, 0]] - a[:, [1, 2, 2]]))
    best = np.argmin(gap, axis=1)
    i = np.array([0, 1, 0])[best]
    j = np.array([1, 2, 2])[best]
    return np.r_[o1, order[three + i]], np.r_[o2, order[three + j]]


def chain(seg: Ints, nodes: Floats) -> Polylines:
    """Chain segments ``seg`` (s, 2) node ids into polylines through their nodes (see
    :func:`_junction_pairs` for which way a chain goes on at a junction)."""
    s = len(seg)
    if s == 0:
        return Polylines.empty()
    src = seg.ravel()  # dart 2i: seg[i, 0] -> seg[i, 1]; dart 2i + 1: the reverse
    dst = seg[:, ::-1].ravel()
    d = 2 * s
    steps = int(np.ceil(np.log2(d + 1))) + 1
    o1, o2 = _junction_pairs(src, dst, nodes)
    succ = np.full(d, -1, np.int64)
    succ[o1 ^ 1], succ[o2 ^ 1] = o2, o1
    pred = np.full(d, -1, np.int64)
    has = np.flatnonzero(succ >= 0)
    pred[succ[has]] = has

    # Cut each cycle before the dart of its lowest segment: both directions of a cycle then
    # start on one segment, and the direction starting on its even (forward) dart is kept.
    jump, low = succ.copy(), np.arange(d) >> 1
    for _ in range(steps):
        ok = np.flatnonzero(jump >= 0)
        if len(ok) == 0:
            break
        low[ok] = np.minimum(low[ok], low[jump[ok]])
        jump[ok] = jump[jump[ok]]
    cyclic = jump >= 0  # jumping never reaches an end on a cycle
    cut = np.flatnonzero(cyclic & (low == np.arange(d) >> 1))
    succ[pred[cut]] = -1
    pred[cut] = -1

    tail, dist = _jump_to_end(succ, steps)
    head, _ = _jump_to_end(pred, steps)
    keep = np.flatnonzero(np.where(cyclic, head % 2 == 0, tail < (head ^ 1)))
    order = keep[np.lexsort((-dist[keep], tail[keep]))]  # chain by chain, head to tail
    chain_id = tail[order]
    starts = np.flatnonzero(np.r_[True, chain_id[1:] != chain_id[:-1]])
    count = len(starts)
    sizes = np.diff(np.append(starts, len(order))) + 1
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    node_of = np.empty(offsets[-1], np.int64)
    at = np.arange(len(order)) + np.repeat(np.arange(count), sizes - 1)
    node_of[at] = src[order]
    node_of[offsets[1:] - 1] = dst[order[np.append(starts[1:], len(order)) - 1]]
    closed = cyclic[order[starts]] | (node_of[offsets[:-1]] == node_of[offsets[1:] - 1])
    return Polylines(nodes[node_of], offsets, closed)


def snap_ends(seg: Ints, nodes: Floats, radius: float) -> tuple[Ints, Floats]:
    """Free ends (degree-1 nodes) within ``radius`` pixels of each other made one node.

    Visible runs of a contour that folds behind itself end inside edges, a fraction of a
    pixel from where the contour goes on (on another edge); joining those ends keeps the
    contour one stroke. Segments whose two ends meet (shorter than ``radius``) are dropped,
    and so is a segment joining the same two nodes as an earlier one.
    """
    deg = np.bincount(seg.ravel(), minlength=len(nodes))
    free = np.flatnonzero(deg == 1)
    if len(free) < 2 or radius <= 0:
        return seg, nodes
    pairs = cKDTree(nodes[free, :2]).query_pairs(radius, output_type="ndarray")
    if len(pairs) == 0:
        return seg, nodes
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(free), len(free)))
    _, label = connected_components(graph, directed=False)
    # Each group of ends becomes its lowest node id.
    lowest = np.full(label.max() + 1, len(nodes), np.int64)
    np.minimum.at(lowest, label, free)
    target = np.arange(len(nodes))
    target[free] = lowest[label]
    seg = target[seg]
    seg = seg[seg[:, 0] != seg[:, 1]]
    # Two segments between one pair of nodes (a fold of the line whose ends were joined)
    # would draw one stroke out and back over itself: keep the first.
    key = seg.min(axis=1) * len(nodes) + seg.max(axis=1)
    order = np.argsort(key, kind="stable")
    first = order[np.r_[True, key[order][1:] != key[order][:-1]]] if len(seg) else order
    return seg[np.sort(first)], nodes


def chain_runs(runs: Runs, edges: Edges, points: Floats, *, snap: float = 0.0) -> Polylines:
    """Runs (one state) on ``edges`` with vertex positions ``points`` -> chained polylines,
    free ends within ``snap`` pixels joined."""
    return chain(*snap_ends(*run_segments(runs, edges, points), snap))


def simplify(lines: Polylines, tolerance: float) -> Polylines:
    """Douglas–Peucker on every polyline at once, in pixels (x, y); ends are kept.

    Each pass finds, in every span between two kept points, the point farthest from the
    span's chord and keeps it if it lies more than ``tolerance`` away; passes repeat until
    none is added (about log2 of the longest polyline's length for typical curves). A span
    that gains no point is final, so each pass looks only at the spans split by the last.
    """
    n = len(lines.points)
    if n == 0:
        return lines
    x = np.ascontiguousarray(lines.points[:, 0])
    y = np.ascontiguousarray(lines.points[:, 1])
    kept = np.zeros(n, bool)
    kept[lines.offsets[:-1]] = True
    kept[lines.offsets[1:] - 1] = True
    live = np.flatnonzero(~kept)  # the points of spans that may still split, in order
    while len(live):
        ends = np.flatnonzero(kept)
        after = np.searchsorted(ends, live)  # each live point lies between ends[after - 1] and ends[after]
        a, b = ends[after - 1], ends[after]
        abx, aby = x[b] - x[a], y[b] - y[a]
        apx, apy = x[live] - x[a], y[live] - y[a]
        norm = np.hypot(abx, aby)
        chord = norm > 1e-12
        dist = np.abs(abx * apy - aby * apx) / np.where(chord, norm, 1.0)
        if not chord.all():  # distance to the point ``a`` where the chord is a point (loops)
            dist[~chord] = np.hypot(apx[~chord], apy[~chord])
        opens = np.empty(len(live), bool)  # the first live point of each span
        opens[0] = True
        np.not_equal(a[1:], a[:-1], out=opens[1:])
        span_max = np.maximum.reduceat(dist, np.flatnonzero(opens))[np.cumsum(opens) - 1]
        add = (dist > tolerance) & (dist >= span_max)
        if not add.any():
            break
        kept[live[add]] = True
        live = live[(span_max > tolerance) & ~add]  # spans whose farthest point was kept split
    owner = lines.owner()[kept]
    sizes = np.bincount(owner, minlength=len(lines))
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    return Polylines(lines.points[kept], offsets, lines.closed)


def simplify_each(parts: list[Polylines], tolerance: float) -> list[Polylines]:
    """:func:`simplify` of each of ``parts``, in one call (the passes' fixed cost once):
    every polyline is simplified on its own, so each part comes out as alone."""
    whole = simplify(Polylines.concat(parts), tolerance)
    bounds = np.cumsum([0, *(len(p) for p in parts)])
    return [whole.take(np.arange(a, b)) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


def trim(lines: Polylines, length: float) -> tuple[Polylines, Ints]:
    """Open polylines shortened by ``length`` pixels at both ends (halo shortening); those
    shorter than ``2 × length`` vanish. Closed loops are kept whole.

    Returns
    -------
    The trimmed polylines, and (p',) int64: the input polyline each came from.
    """
    if length <= 0 or len(lines) == 0:
        return lines, np.arange(len(lines))
    xy = lines.points[:, :2]
    owner = lines.owner()
    step = np.hypot(*np.diff(xy, axis=0).T)
    step = np.r_[0.0, step]
    step[lines.offsets[:-1]] = 0.0
    arc = np.cumsum(step)
    arc -= np.repeat(arc[lines.offsets[:-1]], lines.sizes)
    total = arc[lines.offsets[1:] - 1]
    lo = np.where(lines.closed, -np.inf, length)[owner]
    hi = np.where(lines.closed, np.inf, total - length)[owner]
    # Keep points strictly inside [lo, hi], plus the cut points interpolated on each end.
    inside = (arc > lo) & (arc < hi)
    first_in = np.r_[True, owner[1:] != owner[:-1]]
    last_in = np.r_[owner[1:] != owner[:-1], True]
    live = (total > 2 * length) | lines.closed
    cut_start = np.flatnonzero(live[owner] & first_in & ~lines.closed[owner])
    cut_end = np.flatnonzero(live[owner] & last_in & ~lines.closed[owner])
    key = arc + (total.max() + 1.0) * owner  # arcs of all lines in one sorted array
    starts = _point_at(lines, key, owner[cut_start], np.full(len(cut_start), length), total)
    ends = _point_at(lines, key, owner[cut_end], total[owner[cut_end]] - length, total)
    keep = inside & live[owner]
    pts = np.vstack([lines.points[keep], starts, ends])
    key_owner = np.concatenate([owner[keep], owner[cut_start], owner[cut_end]])
    key_arc = np.concatenate([arc[keep], np.full(len(starts), -np.inf), np.full(len(ends), np.inf)])
    order = np.lexsort((key_arc, key_owner))
    pts, key_owner = pts[order], key_owner[order]
    sizes = np.bincount(key_owner, minlength=len(lines))
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    which = np.flatnonzero(sizes >= 2)
    return Polylines(pts, offsets, lines.closed).take(which), which


def _point_at(lines: Polylines, key: Floats, line: Ints, at: Floats, total: Floats) -> Floats:
    """(m, 3): the point at arc length ``at`` on each polyline ``line``; ``key`` is every
    point's arc length plus ``(max total + 1) × its polyline``, hence sorted."""
    stride = total.max() + 1.0
    lo, hi = lines.offsets[line], lines.offsets[line + 1]
    j = np.clip(np.searchsorted(key, at + stride * line, side="right"), lo + 1, hi - 1)
    a0, a1 = key[j - 1], key[j]
    span = a1 - a0
    f = np.clip((at + stride * line - a0) / np.where(span > 0, span, 1.0), 0.0, 1.0)[:, None]
    out: Floats = lines.points[j - 1] + (lines.points[j] - lines.points[j - 1]) * f
    return out

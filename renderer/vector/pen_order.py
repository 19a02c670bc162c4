"""Pen order for plotters: paths merged where they touch, simplified, and ordered (each
either way round) to cut pen-up travel.

Pen-up travel of a layer is the sum of the gaps between one path's last point and the
next path's first point, in drawing order (:func:`travel`).

- :func:`merge_touching`: every path end is matched to the nearest end of another path
  within ``tolerance`` when that choice is mutual; matched ends join paths into chains
  (followed with arrays: darts and Wyllie's pointer jumping, as in
  :mod:`renderer.vector.polylines`), each chain one path.
- :func:`greedy_order`: from the origin, always the path with the nearest free end next,
  entered at that end (vpype's ``linesort`` does the same). This one step is sequential —
  each choice depends on the last — so it is a loop over paths, with the k-d tree of free
  ends rebuilt whenever half of it is used up (``O(p log p)`` in all).
- :func:`two_opt`: improves the greedy tour with 2-opt moves, each reversing a run of paths
  (and every path in it): for the gap after path i, the best move through one of the ends
  nearest either side of the gap (neighbour lists, left at the first end as far as the
  gap is long) is taken when it shortens the tour; a few sweeps.

Both read one table of every end's ``TABLE`` nearest ends (:func:`nearest_ends`, one k-d
tree query), found once per layer.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

from renderer.vector.polylines import Polylines, _jump_to_end, simplify

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]
EndTable = list[list[int]]  # per path end, the ids of the ends nearest it, nearest first

TABLE = 16  # nearest ends kept per end, for the greedy walk and the 2-opt candidates
FALLBACK = 64  # free ends asked of the k-d tree at once when the table is used up (doubled if all used)
SWEEPS = 2  # 2-opt passes over the tour (each later one gains less)
MIN_GAIN = 1e-9  # pixels: a 2-opt move must shorten the tour by more


def travel(lines: Polylines) -> float:
    """Pen-up length: gaps between consecutive paths (pixels, or whatever the points are in)."""
    if len(lines) < 2:
        return 0.0
    ends = lines.points[lines.offsets[1:-1] - 1, :2]
    starts = lines.points[lines.offsets[1:-1], :2]
    return float(np.hypot(*(starts - ends).T).sum())


def optimize(lines: Polylines, *, merge: float, tolerance: float) -> Polylines:
    """``lines`` merged within ``merge``, simplified within ``tolerance``, ordered."""
    if len(lines) < 2:
        return lines
    merged = merge_touching(lines, merge)
    if len(merged) < len(lines):  # joints to smooth out (the drawing's paths are simplified already)
        lines = simplify(merged, tolerance)
    near = nearest_ends(end_points(lines))
    order, flip = greedy_order(lines, near)
    order, flip = two_opt(lines, order, flip, near)
    return oriented(lines, order, flip)


def _ends(lines: Polylines) -> tuple[Floats, Floats]:
    return lines.points[lines.offsets[:-1], :2], lines.points[lines.offsets[1:] - 1, :2]


def merge_touching(lines: Polylines, tolerance: float) -> Polylines:
    """Open paths whose ends lie within ``tolerance`` of each other joined into one.

    End ``2i`` is path i's first point, ``2i + 1`` its last. A dart ``2i`` walks path i
    forward (in at end 2i, out at 2i + 1), ``2i + 1`` backward; the dart after ``d`` enters
    at the end matched to ``d``'s exit end ``d ^ 1``: ``next[d] = partner[d ^ 1]``.
    """
    p = len(lines)
    start, end = _ends(lines)
    xy = np.empty((2 * p, 2))
    xy[0::2], xy[1::2] = start, end
    open_ = ~lines.closed & (np.hypot(*(end - start).T) > tolerance)
    usable = np.repeat(open_, 2)
    partner = np.full(2 * p, -1, np.int64)
    ids = np.flatnonzero(usable)
    if len(ids) >= 2:
        k = min(3, len(ids))
        dist, near = cKDTree(xy[ids]).query(xy[ids], k=k)
        near = ids[near]
        # the nearest end that is not this end nor the other end of the same path
        other = (near // 2) != (ids // 2)[:, None]
        first = np.argmax(other, axis=1)
        rows = np.arange(len(ids))
        cand = np.where(other[rows, first] & (dist[rows, first] <= tolerance), near[rows, first], -1)
        best = np.full(2 * p, -1, np.int64)
        best[ids] = cand
        mutual = (best >= 0) & (best[np.maximum(best, 0)] == np.arange(2 * p))
        partner[mutual] = best[mutual]
    if not (partner >= 0).any():
        return lines
    darts = np.arange(2 * p)
    nxt = partner[darts ^ 1]
    # A cycle of paths has no head (a dart entering at an unmatched end): cut each before
    # its lowest dart. Its two directions are two components; the one whose lowest dart is
    # even (forward on its lowest path) is kept.
    linked = nxt >= 0
    graph = coo_matrix((np.ones(int(linked.sum())), (darts[linked], nxt[linked])), shape=(2 * p, 2 * p))
    _, comp = connected_components(graph, directed=True, connection="weak")
    free_in = partner < 0
    comp_open = np.zeros(int(comp.max()) + 1, bool)
    np.logical_or.at(comp_open, comp, free_in)
    lowest = np.full(len(comp_open), 2 * p, np.int64)
    np.minimum.at(lowest, comp, darts)
    cut = ~comp_open[comp] & (darts == lowest[comp])
    nxt[np.isin(nxt, np.flatnonzero(cut))] = -1
    last, to_end = _jump_to_end(nxt, int(np.ceil(np.log2(2 * p))) + 1)
    # each open chain exists in both directions: keep the one whose head is below its reverse's
    keep = (free_in & (darts <= (last ^ 1))) | (cut & (darts % 2 == 0))
    heads = np.flatnonzero(keep)
    chain_by_last = np.full(2 * p, -1, np.int64)
    chain_by_last[last[heads]] = np.arange(len(heads))
    chain = chain_by_last[last]
    member = np.flatnonzero(chain >= 0)
    rank = to_end[heads][chain[member]] - to_end[member]
    order = member[np.lexsort((rank, chain[member]))]
    return _splice(lines, order, chain[order])


def _splice(lines: Polylines, darts: Ints, chain: Ints) -> Polylines:
    """Paths ``darts // 2`` in order, reversed for odd darts, concatenated per ``chain``."""
    path = darts // 2
    back = darts % 2 == 1
    sizes = lines.sizes[path]
    start = np.repeat(lines.offsets[:-1][path], sizes)
    local = np.arange(int(sizes.sum())) - np.repeat(np.cumsum(sizes) - sizes, sizes)
    flip = np.repeat(back, sizes)
    idx = start + np.where(flip, np.repeat(sizes, sizes) - 1 - local, local)
    points = lines.points[idx]
    per_chain = np.bincount(chain, weights=sizes, minlength=int(chain.max()) + 1 if len(chain) else 0)
    offsets = np.concatenate([[0], np.cumsum(per_chain)]).astype(np.int64)
    single = np.bincount(chain) == 1
    closed = single & lines.closed[path[np.searchsorted(chain, np.arange(len(single)))]]
    return Polylines(points, offsets, closed)


def end_points(lines: Polylines) -> Floats:
    """(2p, 2) every path end: end ``e`` is path ``e % p``'s first point, its last when ``e >= p``."""
    start, end = _ends(lines)
    xy: Floats = np.vstack([start, end])
    return xy


def nearest_ends(xy: Floats) -> EndTable:
    """For every end of ``xy`` (2p, 2), the ids of the ``TABLE + 1`` ends nearest it,
    nearest first (itself first of all): a k-d tree query, as Python lists (read per step)."""
    near: EndTable = cKDTree(xy).query(xy, k=min(TABLE + 1, len(xy)))[1].tolist()
    return near


def greedy_order(lines: Polylines, near: EndTable | None = None) -> tuple[Ints, NDArray[np.bool_]]:
    """Order and reversal: from (0, 0), the path with the nearest free end next.

    Sequential by nature (each step starts where the last ended): a loop over paths on
    Python scalars. ``near`` (:func:`nearest_ends`, found here when None): the nearest ends
    of every end, which answer most steps; the k-d tree of the free ends is asked only
    when all of those are used, and rebuilt from the free ends when half of it is used.
    """
    p = len(lines)
    xy = end_points(lines)  # end e: path e % p, its last point when e >= p
    taken = bytearray(2 * p)  # per end: its path is drawn
    order: list[int] = []
    # The pen always stands on a path end: each end's nearest ends, found once, answer
    # most steps; the tree is asked only when all of them are used.
    table = nearest_ends(xy) if near is None else near
    ids_list: list[int] = []
    tree: cKDTree | None = None
    pts = xy.tolist()
    at: list[float] = [0.0, 0.0]
    here = -1  # the end the pen stands on; -1 at the origin
    dead = 0
    for _ in range(p):
        e = -1
        if here >= 0:
            for c in table[here]:
                if not taken[c]:
                    e = c
                    break
        if e < 0:
            if tree is None or dead * 2 > len(ids_list):  # half the tree is used ends: rebuild it
                ids = np.flatnonzero(np.frombuffer(bytes(taken), np.uint8) == 0)
                ids_list = ids.tolist()
                tree = cKDTree(xy[ids])
                dead = 0
            k = min(FALLBACK, len(ids_list))
            while e < 0:
                for n in np.atleast_1d(tree.query(at, k=k)[1]).tolist():
                    c = ids_list[n]
                    if not taken[c]:
                        e = c
                        break
                k = min(2 * k, len(ids_list))
        order.append(e)
        here = e - p if e >= p else e + p  # out at the other end
        taken[e] = taken[here] = 1
        dead += 2
        at = pts[here]
    entered = np.asarray(order, np.int64)
    return entered % p, entered >= p


def two_opt(lines: Polylines, order: Ints, flip: NDArray[np.bool_],
            near: EndTable | None = None) -> tuple[Ints, NDArray[np.bool_]]:
    """2-opt on the open tour of oriented paths: reversing positions i+1..j replaces the gaps
    (out_i -> in_{i+1}) and (out_j -> in_{j+1}) by (out_i -> out_j) and (in_{i+1} -> in_{j+1});
    the gaps inside the run keep their lengths.

    Neighbour lists (Bentley's 2-opt): a move gains only if one of its new gaps is shorter
    than the old gap it starts from, so for the gap at i the candidates are the ends
    nearest ``out_i`` that are exits of later paths (out_j: reverse i+1..j) and those
    nearest ``in_{i+1}`` that are entries of later paths (in_{j+1}: the same move seen
    from its other new gap), each list walked nearest first and left at the first end as
    far as the gap itself. ``near``: every end's nearest ends (:func:`nearest_ends`,
    static: distances between ends do not change). The best move of each i is applied at
    once; sweeps over the tour until one finds nothing (at most ``SWEEPS``).

    The tour is kept by position (entry and exit end of the path at each position), so a
    reversal is a few list slices (C, not a Python loop over the run); where each path now
    is (``slot``) is scattered by numpy.
    """
    p = len(order)
    if p < 4:
        return order, flip
    xy = end_points(lines)  # end e: path e % p, its last point when e >= p
    if near is None:
        near = nearest_ends(xy)
    pts = xy.tolist()
    ins = (order + p * flip).tolist()  # the end the pen comes in at, per position
    outs = (order + p * ~flip).tolist()
    slot = np.empty(p, np.int64)
    slot[order] = np.arange(p)  # slot[path]: its position; scattered by numpy, read through
    at = slot.data  # a memoryview of it (Python ints, no numpy scalars)
    for _ in range(SWEEPS):
        improved = False
        for i in range(p - 1):
            ox, oy = pts[outs[i]]
            nx, ny = pts[ins[i + 1]]
            gap_i = math.hypot(nx - ox, ny - oy)
            best, best_j = MIN_GAIN, -1
            for e in near[outs[i]]:  # new gap out_i -> out_j
                jx, jy = pts[e]
                d = math.hypot(jx - ox, jy - oy)
                if d >= gap_i:
                    break
                j = at[e % p]
                if j <= i or outs[j] != e:
                    continue
                gain = gap_i - d
                if j + 1 < p:
                    rx, ry = pts[ins[j + 1]]
                    gain += math.hypot(rx - jx, ry - jy) - math.hypot(rx - nx, ry - ny)
                if gain > best:
                    best, best_j = gain, j
            for e in near[ins[i + 1]]:  # new gap in_{i+1} -> in_{j+1}
                rx, ry = pts[e]
                d = math.hypot(rx - nx, ry - ny)
                if d >= gap_i:
                    break
                k = at[e % p]
                if k <= i + 1 or ins[k] != e:
                    continue
                jx, jy = pts[outs[k - 1]]
                gain = gap_i - d + math.hypot(rx - jx, ry - jy) - math.hypot(jx - ox, jy - oy)
                if gain > best:
                    best, best_j = gain, k - 1
            if best_j < 0:
                continue
            a, b = i + 1, best_j + 1  # the run a..b-1 turns round: entries and exits swap
            ins[a:b], outs[a:b] = outs[a:b][::-1], ins[a:b][::-1]
            run = np.asarray(ins[a:b]) % p
            slot[run] = np.arange(a, b)
            improved = True
        if not improved:
            break
    entry = np.asarray(ins, np.int64)
    return entry % p, entry >= p


def oriented(lines: Polylines, order: Ints, flip: NDArray[np.bool_]) -> Polylines:
    """The paths ``order``, each reversed where ``flip``."""
    darts = order * 2 + flip.astype(np.int64)
    return _splice(lines, darts, np.arange(len(order)))

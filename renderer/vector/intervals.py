"""Sets of parameter intervals on edges: clipping by linear constraints, unions, tiny pieces.

An interval set is three arrays ``(edge, lo, hi)`` of one length, ``lo <= hi``, ``edge`` the
row of the edge each interval lies on and ``lo, hi`` fractions of that edge (0 and 1 at its
vertices). :func:`union` returns them sorted by edge, then along it, disjoint.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]
Intervals = tuple[Ints, Floats, Floats]  # edge (r,), lo (r,), hi (r,)


def clip_linear(lo: Floats, hi: Floats, alpha: Floats, beta: Floats) -> tuple[Floats, Floats]:
    """``[lo, hi]`` (m,) narrowed to where ``alpha + beta t >= 0`` (m,) (empty: ``lo > hi``).

    ``t >= -alpha / beta`` where ``beta > 0``, ``t <= -alpha / beta`` where ``beta < 0``;
    where ``beta`` is 0 the constraint holds everywhere or nowhere, as ``alpha``'s sign says.
    """
    flat = beta == 0.0
    root = -alpha / np.where(flat, 1.0, beta)
    new_lo = np.where(flat, np.where(alpha >= 0.0, lo, np.inf), np.where(beta > 0.0, np.maximum(lo, root), lo))
    new_hi = np.where(flat, hi, np.where(beta < 0.0, np.minimum(hi, root), hi))
    return new_lo, new_hi


def union(edge: Ints, lo: Floats, hi: Floats, *, gap: Floats | None = None) -> Intervals:
    """The union of the intervals per edge, sorted and disjoint; empty ones (``lo > hi``)
    dropped. ``gap`` (per edge, fraction): intervals closer than that on one edge merge.

    Sorted by (edge, lo), an interval starts a new piece where its ``lo`` passes the running
    maximum of ``hi`` over the earlier intervals of its edge (plus ``gap``). Offsetting every
    value by ``2 * edge`` keeps the running maximum within each edge (fractions lie in [0, 1]).
    """
    keep = lo <= hi
    edge, lo, hi = edge[keep], lo[keep], hi[keep]
    if len(edge) == 0:
        return edge, lo, hi
    order = np.lexsort((lo, edge))
    edge, lo, hi = edge[order], lo[order], hi[order]
    slack = np.zeros(len(edge)) if gap is None else gap[edge]
    reach = np.maximum.accumulate(hi + 2.0 * edge)
    start = np.ones(len(edge), bool)
    start[1:] = (edge[1:] != edge[:-1]) | (lo[1:] + 2.0 * edge[1:] > reach[:-1] + slack[1:])
    first = np.flatnonzero(start)
    return edge[first], lo[first], np.maximum.reduceat(hi, first)


def drop_short(intervals: Intervals, minimum: Floats) -> Intervals:
    """The intervals at least ``minimum`` (per edge, fraction) long."""
    edge, lo, hi = intervals
    keep = hi - lo >= minimum[edge]
    return edge[keep], lo[keep], hi[keep]


def contains(intervals: Intervals, edge: Ints, t: Floats) -> NDArray[np.bool_]:
    """(s,) bool: ``t`` on ``edge`` lies in one of the (sorted, disjoint) ``intervals``."""
    e, lo, hi = intervals
    if len(e) == 0:
        return np.zeros(len(edge), bool)
    i = np.searchsorted(lo + 2.0 * e, t + 2.0 * edge, side="right") - 1
    j = np.maximum(i, 0)
    inside: NDArray[np.bool_] = (i >= 0) & (e[j] == edge) & (hi[j] >= t)
    return inside


def pieces(intervals: Intervals, lo: Floats, hi: Floats, edges: Ints) -> tuple[Ints, Floats, Floats, NDArray[np.bool_]]:
    """Each of ``edges`` (k,) from ``lo`` to ``hi`` (k,) split at the (sorted, disjoint)
    ``intervals`` inside it: the pieces in edge order, then along the edge, and whether each
    is one of the intervals (``False``: a piece between them or at an end).

    Every edge's bounds are listed as ``lo, (lo_1, hi_1), ..., hi``; consecutive bounds
    are the pieces, alternately outside and inside; empty pieces are dropped.
    """
    e, a, b = intervals
    edge = np.concatenate([edges, e, e, edges])
    t = np.concatenate([lo, a, b, hi])
    code = np.concatenate([np.zeros(len(edges)), np.ones(len(e)), np.full(len(e), 2.0), np.full(len(edges), 3.0)])
    order = np.lexsort((code, t, edge))
    edge, t = edge[order], t[order]
    first = np.flatnonzero(np.r_[True, edge[1:] != edge[:-1]])
    rank = np.arange(len(edge)) - np.repeat(first, np.diff(np.r_[first, len(edge)]))
    nxt = np.flatnonzero(np.r_[edge[1:] == edge[:-1], False])
    t0, t1 = t[nxt], t[nxt + 1]
    inside = rank[nxt] % 2 == 1
    keep = t1 > t0
    return edge[nxt][keep], t0[keep], t1[keep], inside[keep]

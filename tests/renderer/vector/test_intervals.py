"""Interval sets on edges against a dense grid of t (brute force), and the exact occlusion
intervals of a triangle over a segment against point-in-triangle tests."""

from __future__ import annotations

import numpy as np

from renderer.vector.intervals import clip_linear, contains, drop_short, pieces, union
from renderer.vector.occluders import occluded_intervals
from renderer.vector.screen import Screen

GRID = np.linspace(0.0, 1.0, 2001)


def _member(edge: np.ndarray, lo: np.ndarray, hi: np.ndarray, e: int) -> np.ndarray:
    m = edge == e
    return ((GRID[:, None] >= lo[m]) & (GRID[:, None] <= hi[m])).any(axis=1)


def test_clip_linear_keeps_exactly_where_the_constraint_holds() -> None:
    rng = np.random.default_rng(1)
    alpha, beta = rng.normal(size=200), rng.normal(size=200)
    beta[:20] = 0.0  # constant constraints: everywhere or nowhere
    lo, hi = clip_linear(np.zeros(200), np.ones(200), alpha, beta)
    for i in range(200):
        holds = alpha[i] + beta[i] * GRID >= 0
        inside = (GRID >= lo[i]) & (GRID <= hi[i])
        near_root = np.abs(alpha[i] + beta[i] * GRID) < 1e-9
        assert np.array_equal(holds | near_root, inside | near_root), i


def test_union_is_sorted_disjoint_and_covers_the_same_points() -> None:
    rng = np.random.default_rng(2)
    edge = rng.integers(0, 5, 300)
    lo = rng.uniform(0, 1, 300)
    hi = lo + rng.uniform(-0.05, 0.1, 300)  # some empty (lo > hi)
    e, a, b = union(edge, lo, hi)
    assert np.all(np.diff(e) >= 0) and np.all(a <= b)
    same = np.flatnonzero(e[1:] == e[:-1])
    assert np.all(a[same + 1] > b[same])  # disjoint
    for k in range(5):
        assert np.array_equal(_member(edge, lo, hi, k), _member(e, a, b, k))


def test_union_gap_merges_close_intervals_and_drop_short_removes_small_ones() -> None:
    edge = np.array([0, 0, 0, 1])
    lo, hi = np.array([0.1, 0.25, 0.6, 0.5]), np.array([0.2, 0.3, 0.7, 0.52])
    e, a, b = union(edge, lo, hi, gap=np.array([0.1, 0.1]))
    assert e.tolist() == [0, 0, 1] and a.tolist() == [0.1, 0.6, 0.5] and b.tolist() == [0.3, 0.7, 0.52]
    kept = drop_short((e, a, b), np.array([0.05, 0.05]))
    assert kept[0].tolist() == [0, 0] and kept[1].tolist() == [0.1, 0.6]


def test_contains_and_pieces_partition_each_edge() -> None:
    intervals = union(np.array([0, 0, 2]), np.array([0.2, 0.5, 0.0]), np.array([0.3, 0.9, 0.4]))
    assert contains(intervals, np.array([0, 0, 0, 1, 2, 2]), np.array([0.25, 0.4, 0.9, 0.5, 0.0, 0.41])).tolist() == [
        True, False, True, False, True, False]
    edge, t0, t1, inside = pieces(intervals, np.zeros(3), np.ones(3), np.arange(3))
    assert edge.tolist() == [0, 0, 0, 0, 0, 1, 2, 2]
    assert t0.tolist() == [0.0, 0.2, 0.3, 0.5, 0.9, 0.0, 0.0, 0.4]
    assert t1.tolist() == [0.2, 0.3, 0.5, 0.9, 1.0, 1.0, 0.4, 1.0]
    assert inside.tolist() == [False, True, False, True, False, False, True, False]


def _inside(tri: np.ndarray, p: np.ndarray) -> np.ndarray:
    def side(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return (b[0] - a[0]) * (p[:, 1] - a[1]) - (b[1] - a[1]) * (p[:, 0] - a[0])

    s = np.stack([side(tri[0], tri[1]), side(tri[1], tri[2]), side(tri[2], tri[0])])
    return (s >= 0).all(axis=0) | (s <= 0).all(axis=0)


def test_occluded_intervals_match_point_tests_on_random_triangles() -> None:
    rng = np.random.default_rng(3)
    n = 60
    tris = rng.uniform(0, 10, (n, 3, 3))
    points = tris.reshape(-1, 3).copy()
    screen = Screen(points, np.ones(len(points), bool), np.arange(3 * n, dtype=np.int32).reshape(n, 3))
    a, b = rng.uniform(0, 10, (n, 3)), rng.uniform(0, 10, (n, 3))
    edge = np.arange(n)
    c_lo, c_hi, n_lo, n_hi = occluded_intervals(screen, edge, edge, a, b, np.zeros(n), np.ones(n))
    for i in range(n):
        p = a[i] + (b[i] - a[i]) * GRID[:, None]
        cov = _inside(tris[i], p[:, :2])
        # the triangle's plane depth at each point, by barycentrics (solve)
        m = np.c_[tris[i][:, :2], np.ones(3)].T
        w = np.linalg.solve(m, np.c_[p[:, :2], np.ones(len(p))].T)
        nearer = cov & (w.T @ tris[i][:, 2] < p[:, 2] - 1e-5)
        got_cov = (GRID >= c_lo[i]) & (GRID <= c_hi[i])
        got_near = (GRID >= n_lo[i]) & (GRID <= n_hi[i])
        assert (got_cov != cov).sum() <= 2, i  # the grid points at the ends may round either way
        assert (got_near != nearer).sum() <= 2, i

"""Chaining, simplification and trimming of polylines, on hand-made segment graphs."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest

from renderer.vector.polylines import Polylines, chain, chain_runs, simplify, simplify_each, trim
from renderer.vector.visibility import Runs


def _nodes(xy: list[tuple[float, float]]) -> np.ndarray:
    return np.array([[x, y, 0.0] for x, y in xy])


def _lines(p: Polylines) -> list[list[tuple[float, float]]]:
    return [[tuple(q) for q in p.points[a:b, :2].tolist()] for a, b in pairwise(p.offsets)]


def _cyclic_key(pts: list[tuple[float, float]]) -> tuple[tuple[float, float], ...]:
    ring = pts[:-1]
    turns = [ring[i:] + ring[:i] for i in range(len(ring))]
    return min(tuple(t) for t in turns + [list(reversed(t)) for t in turns])


def test_a_loop_is_one_closed_polyline_in_any_segment_order() -> None:
    square = _nodes([(0, 0), (1, 0), (1, 1), (0, 1)])
    seg = np.array([[0, 1], [1, 2], [2, 3], [3, 0]])
    loops = set()
    for perm in ([0, 1, 2, 3], [2, 0, 3, 1], [3, 2, 1, 0]):
        out = chain(seg[perm], square)
        assert len(out) == 1 and out.closed.tolist() == [True]
        pts = _lines(out)[0]
        assert len(pts) == 5 and pts[0] == pts[-1]
        loops.add(_cyclic_key(pts))
        again = chain(seg[perm], square)
        assert np.array_equal(again.points, out.points), "same segments, different output"
    assert loops == {((0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0))}


def _ends(p: Polylines) -> list[list[tuple[float, float]]]:
    return sorted(sorted([line[0], line[-1]]) for line in _lines(p))


def test_a_t_junction_keeps_its_bar_and_ends_its_stem() -> None:
    # Bar 0-1-2, stem 3-4-1 meeting it at node 1 (degree 3), and a detached path 5-6-7.
    nodes = _nodes([(0, 0), (1, 0), (2, 0), (1, 2), (1, 1), (5, 5), (6, 5), (7, 5)])
    seg = np.array([[0, 1], [1, 2], [3, 4], [4, 1], [6, 5], [6, 7]])
    out = chain(seg, nodes)
    assert len(out) == 3 and not out.closed.any()
    assert _ends(out) == [[(0.0, 0.0), (2.0, 0.0)], [(1.0, 0.0), (1.0, 2.0)], [(5.0, 5.0), (7.0, 5.0)]]
    assert sorted(out.sizes.tolist()) == [3, 3, 3]


def test_crossings_go_straight_on_and_odd_junctions_end_chains() -> None:
    # An X through node 0 (degree 4) and a five-armed star through node 5 (degree 5).
    x = _nodes([(0, 0), (1, 1), (-1, -1), (1, -1), (-1, 1)])
    star = _nodes([(10, 0)] + [(10 + np.cos(a), np.sin(a)) for a in np.linspace(0, 2 * np.pi, 5, endpoint=False)])
    nodes = np.vstack([x, star])
    seg = np.array([[0, 1], [0, 2], [0, 3], [0, 4]] + [[5, 6 + i] for i in range(5)])
    out = chain(seg, nodes)
    lines = _lines(out)
    assert len(lines) == 2 + 5
    assert sorted(len(line) for line in lines) == [2, 2, 2, 2, 2, 3, 3]
    straight = [line for line in lines if len(line) == 3]
    assert _ends(chain(seg[:4], x)) == [[(-1.0, -1.0), (1.0, 1.0)], [(-1.0, 1.0), (1.0, -1.0)]]
    assert all(line[1] == (0.0, 0.0) for line in straight)


def test_long_cycle_chains_in_log_passes() -> None:
    n = 5000
    angle = np.linspace(0, 2 * np.pi, n, endpoint=False)
    nodes = np.stack([np.cos(angle), np.sin(angle), np.zeros(n)], axis=1) * 100
    seg = np.stack([np.arange(n), (np.arange(n) + 1) % n], axis=1)
    rng = np.random.default_rng(1)
    seg = seg[rng.permutation(n)]
    flip = rng.random(n) < 0.5
    seg[flip] = seg[flip, ::-1]
    out = chain(seg, nodes)
    assert len(out) == 1 and out.closed[0] and out.sizes[0] == n + 1
    steps = np.hypot(*np.diff(out.points[:, :2], axis=0).T)
    assert np.allclose(steps, steps[0])  # consecutive ring points: the walk follows the ring


def test_partial_runs_end_at_their_own_nodes_and_whole_runs_join() -> None:
    points = _nodes([(0, 0), (10, 0), (20, 0)])
    edges = np.array([[0, 1], [1, 2]], np.int32)
    runs = Runs(np.array([0, 1]), np.array([0.5, 0.0]), np.array([1.0, 0.25]), np.array([True, True]))
    out = chain_runs(runs, edges, points)
    assert _lines(out) in ([[(5.0, 0.0), (10.0, 0.0), (12.5, 0.0)]], [[(12.5, 0.0), (10.0, 0.0), (5.0, 0.0)]])


def test_simplify_drops_collinear_points_and_keeps_corners() -> None:
    x = np.linspace(0, 10, 11)
    line = np.concatenate([np.stack([x, np.zeros(11)], 1), np.stack([np.full(10, 10.0), x[1:]], 1)])
    wiggle = line + 0.05 * (np.arange(21) % 2)[:, None]
    p = Polylines(np.hstack([wiggle, np.zeros((21, 1))]), np.array([0, 21]), np.array([False]))
    out = simplify(p, 0.25)
    assert _lines(out) == [[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)]]
    assert _lines(simplify(p, 0.01)) == _lines(p)


def test_simplify_keeps_a_closed_loop_closed() -> None:
    angle = np.linspace(0, 2 * np.pi, 200)
    ring = np.stack([np.cos(angle) * 50, np.sin(angle) * 50, np.zeros(200)], 1)
    ring[-1] = ring[0]
    out = simplify(Polylines(ring, np.array([0, 200]), np.array([True])), 0.1)
    pts = out.points
    assert 10 < len(pts) < 100 and np.array_equal(pts[0], pts[-1])
    r = np.hypot(pts[:, 0], pts[:, 1])
    assert np.allclose(r, 50)


def _douglas_peucker(xy: np.ndarray, tolerance: float) -> list[int]:
    """Kept indices of one polyline, span by span with a work list: in a span, every point
    at the largest distance from the chord (from its start where the chord is a point) is
    kept when that distance exceeds ``tolerance``, and the span's new pieces are looked at."""
    kept = {0, len(xy) - 1}
    spans = [(0, len(xy) - 1)]
    while spans:
        i, j = spans.pop()
        if j - i < 2:
            continue
        a, b = xy[i], xy[j]
        chord = float(np.hypot(*(b - a)))
        dist = []
        for k in range(i + 1, j):
            ap = xy[k] - a
            cross = abs((b - a)[0] * ap[1] - (b - a)[1] * ap[0])
            dist.append(cross / chord if chord > 1e-12 else float(np.hypot(*ap)))
        top = max(dist)
        if top <= tolerance:
            continue
        new = [i] + [i + 1 + n for n, d in enumerate(dist) if d >= top] + [j]
        kept.update(new)
        spans.extend(pairwise(new))
    return sorted(kept)


@pytest.mark.parametrize("seed", range(6))
def test_simplify_keeps_what_a_span_by_span_douglas_peucker_keeps(seed: int) -> None:
    rng = np.random.default_rng(seed)
    sizes = rng.integers(2, 80, 12)
    walk = np.cumsum(rng.normal(size=(int(sizes.sum()), 2)) * rng.choice([0.05, 0.5, 3.0], (int(sizes.sum()), 1)), axis=0)
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    closed = rng.random(12) < 0.4
    for k in np.flatnonzero(closed):  # loops repeat their first point last
        walk[offsets[k + 1] - 1] = walk[offsets[k]]
    if seed % 2:
        walk = np.round(walk * 2) / 2  # many equal distances: ties are all kept
    lines = Polylines(np.hstack([walk, np.zeros((len(walk), 1))]), offsets, closed)
    for tolerance in (0.05, 0.3, 2.0):
        want = [[tuple(q) for q in walk[a:b][_douglas_peucker(walk[a:b], tolerance)].tolist()]
                for a, b in pairwise(offsets)]
        assert _lines(simplify(lines, tolerance)) == want


def _recursive_douglas_peucker(xy: np.ndarray, tolerance: float) -> list[int]:
    """Recursive Douglas-Peucker on one polyline: the kept indices (ends always)."""
    def farthest(lo: int, hi: int) -> list[int]:
        a, b = xy[lo], xy[hi]
        ab = b - a
        norm = float(np.hypot(*ab))
        inner = xy[lo + 1:hi] - a
        dist = (np.abs(ab[0] * inner[:, 1] - ab[1] * inner[:, 0]) / norm if norm > 1e-12
                else np.hypot(inner[:, 0], inner[:, 1]))
        if len(dist) == 0 or dist.max() <= tolerance:
            return []
        k = lo + 1 + int(np.argmax(dist))
        return [*farthest(lo, k), k, *farthest(k, hi)]
    return [0, *farthest(0, len(xy) - 1), len(xy) - 1]


def test_simplify_keeps_what_recursive_douglas_peucker_keeps_per_polyline() -> None:
    # many polylines at once, open and closed (a chord that is a point), some done after a
    # pass and some after many: each as the textbook recursion on it alone
    rng = np.random.default_rng(2)
    sizes = rng.integers(2, 300, 60)
    closed = rng.random(60) < 0.3
    parts = []
    for size, loop in zip(sizes, closed, strict=True):
        walk = np.cumsum(rng.normal(size=(size, 3)) * rng.uniform(0.05, 3.0), axis=0)
        if loop:
            walk[-1] = walk[0]
        parts.append(walk)
    p = Polylines(np.vstack(parts), np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64), closed)
    out = simplify(p, 0.5)
    for i, part in enumerate(parts):
        want = part[_recursive_douglas_peucker(part[:, :2], 0.5)]
        assert np.array_equal(out.points[out.offsets[i]:out.offsets[i + 1]], want), i


def test_simplify_each_is_each_simplified_alone() -> None:
    rng = np.random.default_rng(4)
    parts = [Polylines.empty()]
    for count in (1, 5, 0, 12):
        sizes = rng.integers(2, 80, count)
        pts = np.cumsum(rng.normal(size=(int(sizes.sum()), 3)), axis=0)
        parts.append(Polylines(pts, np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64), rng.random(count) < 0.2))
    for got, part in zip(simplify_each(parts, 0.3), parts, strict=True):
        want = simplify(part, 0.3)
        assert got.points.tobytes() == want.points.tobytes() and np.array_equal(got.offsets, want.offsets)
        assert np.array_equal(got.closed, want.closed)


@pytest.mark.parametrize("cut", [0.0, 1.5, 4.0])
def test_trim_shortens_open_lines_at_both_ends(cut: float) -> None:
    pts = _nodes([(0, 0), (3, 0), (3, 4), (10, 4)])
    p = Polylines(pts, np.array([0, 4]), np.array([False]))
    out, which = trim(p, cut)
    assert which.tolist() == [0]
    length = np.hypot(*np.diff(out.points[:, :2], axis=0).T).sum()
    assert length == pytest.approx(14.0 - 2 * cut)
    assert out.points[0, :2].tolist() == ([cut, 0.0] if cut <= 3 else [3.0, cut - 3])


def test_trim_drops_short_lines_and_keeps_loops() -> None:
    short = _nodes([(0, 0), (2, 0)])
    loop = _nodes([(0, 0), (5, 0), (5, 5), (0, 0)])
    p = Polylines(np.vstack([short, loop]), np.array([0, 2, 6]), np.array([False, True]))
    out, which = trim(p, 1.5)
    assert which.tolist() == [1] and len(out) == 1 and out.closed.tolist() == [True] and len(out.points) == 4

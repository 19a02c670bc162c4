"""Pen order: merging touching paths (either way round), ordering that cuts travel and
keeps every path, travel as the gaps between consecutive paths."""

from __future__ import annotations

import numpy as np
import pytest

from renderer.vector.pen_order import greedy_order, merge_touching, optimize, oriented, travel, two_opt
from renderer.vector.polylines import Polylines


def _lines(paths: list[list[list[float]]], closed: list[bool] | None = None) -> Polylines:
    pts = np.vstack([np.hstack([np.array(p, float), np.zeros((len(p), 1))]) for p in paths])
    offs = np.concatenate([[0], np.cumsum([len(p) for p in paths])]).astype(np.int64)
    return Polylines(pts, offs, np.array(closed or [False] * len(paths)))


def _paths(lines: Polylines) -> list[list[list[float]]]:
    return [lines.points[a:b, :2].tolist() for a, b in zip(lines.offsets[:-1], lines.offsets[1:], strict=True)]


def test_touching_paths_merge_either_way_round() -> None:
    lines = _lines([[[0, 0], [1, 0]], [[2, 0], [1, 0.1]], [[2, 0.05], [3, 0]], [[5, 5], [6, 6]]])
    merged = _paths(merge_touching(lines, 0.2))
    assert merged == [[[0, 0], [1, 0], [1, 0.1], [2, 0], [2, 0.05], [3, 0]], [[5, 5], [6, 6]]]


def test_ends_farther_than_the_tolerance_stay_apart_and_loops_stay_closed() -> None:
    lines = _lines([[[0, 0], [1, 0]], [[1.5, 0], [2, 0]], [[5, 5], [6, 5], [5, 6], [5, 5]]], [False, False, True])
    merged = merge_touching(lines, 0.2)
    assert len(merged) == 3 and merged.closed.tolist() == [False, False, True]


def test_a_ring_of_paths_becomes_one_path() -> None:
    square = [[[0, 0], [1, 0]], [[1, 0], [1, 1]], [[1, 1], [0, 1]], [[0, 1], [0, 0]]]
    merged = merge_touching(_lines(square), 0.01)
    assert len(merged) == 1 and len(merged.points) == 8


def test_order_keeps_every_path_and_cuts_travel() -> None:
    rng = np.random.default_rng(7)
    a = rng.uniform(0, 500, (2000, 2))
    b = a + rng.normal(0, 8, (2000, 2))
    lines = _lines([[list(p), list(q)] for p, q in zip(a, b, strict=True)])
    order, flip = greedy_order(lines)
    assert sorted(order.tolist()) == list(range(2000))
    greedy = oriented(lines, order, flip)
    better = oriented(lines, *two_opt(lines, order, flip))
    assert travel(better) <= travel(greedy) < 0.05 * travel(lines)
    # the same segments, some reversed
    key = lambda ls: sorted(tuple(sorted(map(tuple, p))) for p in _paths(ls))  # noqa: E731
    assert key(better) == key(lines)


def test_travel_is_the_sum_of_gaps() -> None:
    lines = _lines([[[0, 0], [1, 0]], [[4, 4], [1, 2]], [[1, 1], [0, 0]]])
    assert travel(lines) == 5.0 + 1.0


def test_optimize_is_deterministic() -> None:
    rng = np.random.default_rng(3)
    a = rng.uniform(0, 100, (300, 2))
    lines = _lines([[list(p), list(p + 3)] for p in a])
    first, second = optimize(lines, merge=0.5, tolerance=0.1), optimize(lines, merge=0.5, tolerance=0.1)
    assert np.array_equal(first.points, second.points) and np.array_equal(first.offsets, second.offsets)


def test_two_opt_finds_a_move_seen_only_from_the_entry_side_of_a_gap() -> None:
    """Path 1 is a long detour up and back: the tour gets shorter by walking 3, 2, 1 the
    other way, though from path 0's exit every other exit is farther than the gap it
    leaves; only the ends near path 1's entry (path 2's entry, 1 px away) show the move."""
    lines = _lines([[[-1, 0], [0, 0]], [[10, 0], [10, 20]], [[11, 0], [12, 0]], [[13, 0], [14, 0]]])
    order, flip = np.arange(4), np.zeros(4, bool)
    before = travel(lines)  # 10 + |(10, 20) - (11, 0)| + 1
    after = travel(oriented(lines, *two_opt(lines, order, flip)))
    assert before == pytest.approx(11 + np.hypot(1, 20))
    assert after == pytest.approx(16.0)  # 0 -> 3 (14 px), then 1 px steps back to 1's foot


"""Dispatch policy: affinity among idle workers, coldest otherwise, no starvation."""

from __future__ import annotations

from service.pool.dispatch import IdleWorker, assign


def w(index: int, *held: str) -> IdleWorker:
    return IdleWorker(index, frozenset(held))


def test_nothing_to_do_gives_none() -> None:
    assert assign([], [w(0)], window=2, head_skips=0) is None
    assert assign(["a"], [], window=2, head_skips=0) is None


def test_idle_worker_holding_the_mesh_is_preferred() -> None:
    assert assign(["a"], [w(0, "b"), w(1, "a")], window=2, head_skips=0) == (1, 0)


def test_without_a_holder_the_coldest_idle_worker_takes_the_oldest_job() -> None:
    assert assign(["a"], [w(0, "b", "c"), w(1, "d")], window=2, head_skips=0) == (1, 0)


def test_a_holder_may_take_a_later_job_ahead_of_the_oldest() -> None:
    assert assign(["a", "b"], [w(0, "b")], window=2, head_skips=0) == (0, 1)


def test_the_oldest_job_is_passed_over_at_most_window_times() -> None:
    assert assign(["a", "b"], [w(0, "b")], window=2, head_skips=2) == (0, 0)


def test_affinity_looks_only_inside_the_window() -> None:
    assert assign(["a", "x", "b"], [w(0, "b")], window=2, head_skips=0) == (0, 0)

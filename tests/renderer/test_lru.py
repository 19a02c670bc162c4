"""renderer.lru.LRU: the one bounded cache (meshes, pass objects, framebuffers, line buffers)."""

from __future__ import annotations

from renderer.lru import LRU


def test_evicts_the_least_recently_used_and_releases_it() -> None:
    released: list[str] = []
    cache: LRU[str, str] = LRU(2, on_evict=released.append)
    cache.get_or_make("a", lambda: "A")
    cache.get_or_make("b", lambda: "B")
    assert cache.get("a") == "A"  # a is now the most recent
    cache.get_or_make("c", lambda: "C")
    assert released == ["B"] and cache.keys() == ["a", "c"]


def test_counts_hits_and_misses_and_makes_once() -> None:
    calls: list[int] = []
    cache: LRU[int, int] = LRU(4)
    for _ in range(3):
        cache.get_or_make(1, lambda: calls.append(1) or 10)  # type: ignore[func-returns-value]
    assert calls == [1] and (cache.hits, cache.misses) == (2, 1)
    assert cache.get(2) is None and (cache.hits, cache.misses) == (2, 1)  # get counts neither


def test_pop_and_clear_release_every_entry() -> None:
    released: list[int] = []
    cache: LRU[int, int] = LRU(8, on_evict=released.append)
    for k in range(4):
        cache.get_or_make(k, lambda k=k: k * 10)  # type: ignore[misc]
    assert cache.pop(2) == 20 and cache.pop(2) is None
    cache.clear()
    assert released == [20, 0, 10, 30] and len(cache) == 0 and 0 not in cache

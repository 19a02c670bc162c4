"""GL objects passes keep between frames of one context (sphere maps, image-space buffers).

Owned by the :class:`renderer.Renderer` of that context and released with it, so no pass
keeps a module-level registry.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from renderer.lru import LRU


class PassCache:
    def __init__(self) -> None:
        self._lrus: dict[str, LRU[Any, Any]] = {}

    def lru(self, name: str, capacity: int, release: Callable[[Any], None]) -> LRU[Any, Any]:
        """The named LRU (made on first use); ``release`` frees an evicted entry."""
        cache = self._lrus.get(name)
        if cache is None:
            cache = self._lrus[name] = LRU(capacity, on_evict=release)
        return cache

    def release(self) -> None:
        """Free every entry (no cached framebuffer may be bound)."""
        for cache in self._lrus.values():
            cache.clear()
        self._lrus.clear()

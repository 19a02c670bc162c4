"""A bounded map that forgets the least recently used entry."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Generic, TypeVar

K = TypeVar("K")
V = TypeVar("V")


@dataclass
class LRU(Generic[K, V]):
    """A bounded map that forgets the least recently used entry; counts hits and misses."""

    capacity: int
    on_evict: Callable[[V], None] | None = None
    hits: int = 0
    misses: int = 0
    _items: OrderedDict[K, V] = field(default_factory=OrderedDict)

    def get_or_make(self, key: K, make: Callable[[], V]) -> V:
        if key in self._items:
            self.hits += 1
            self._items.move_to_end(key)
            return self._items[key]
        self.misses += 1
        value = make()
        self._items[key] = value
        while len(self._items) > self.capacity:
            _, old = self._items.popitem(last=False)
            if self.on_evict is not None:
                self.on_evict(old)
        return value

    def get(self, key: K) -> V | None:
        """The value of ``key`` (now the most recent), or None; counts neither hit nor miss."""
        if key not in self._items:
            return None
        self._items.move_to_end(key)
        return self._items[key]

    def keys(self) -> list[K]:
        """Keys, least recently used first."""
        return list(self._items)

    def __contains__(self, key: object) -> bool:
        return key in self._items

    def __len__(self) -> int:
        return len(self._items)

    def pop(self, key: K) -> V | None:
        value = self._items.pop(key, None)
        if value is not None and self.on_evict is not None:
            self.on_evict(value)
        return value

    def clear(self) -> None:
        while self._items:
            _, old = self._items.popitem(last=False)
            if self.on_evict is not None:
                self.on_evict(old)

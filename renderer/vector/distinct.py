"""Distinct int64 keys by sorting: ``np.unique`` of numpy 2.4 hashes, which on keys spread
over a wide range (edge x face pairs, node ids) is an order of magnitude slower than a sort
(400k keys: ~250 ms against ~13 ms on the shared box)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Ints = NDArray[np.int64]


def distinct(keys: Ints) -> Ints:
    """(u,) the distinct values of ``keys`` (n,), ascending."""
    s = np.sort(keys)
    out: Ints = s[np.r_[True, s[1:] != s[:-1]]] if len(s) else s
    return out


def distinct_inverse(keys: Ints) -> tuple[Ints, Ints]:
    """The distinct values of ``keys`` (n,), ascending, and (n,) the index of each key in them."""
    order = np.argsort(keys, kind="stable")
    s = keys[order]
    start = np.r_[True, s[1:] != s[:-1]] if len(s) else np.zeros(0, bool)
    inverse = np.empty(len(keys), np.int64)
    inverse[order] = np.cumsum(start) - 1
    return s[start], inverse

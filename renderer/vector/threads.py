"""The vector path's big array work on every core: numpy releases the GIL inside its loops
(arithmetic, gathers, sorts), so two threads on two halves of a large job run side by side,
while llvmpipe's rasteriser threads, which the PNG uses, stand idle.

The work is split into contiguous parts of about equal weight; the calling thread does the
first part, a lazily made pool the others, and the results come back in order. Parts are
only made when each gets at least ``min_weight`` (below that, the threads' hand-off and the
smaller arrays cost more than the second core gives).
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray

T = TypeVar("T")

MAX_THREADS = 2  # the arrays of one request are not large enough to feed more

_limit: int | None = None  # set by limit(): this process's share of the CPUs
_pool: ThreadPoolExecutor | None = None
_beside: ThreadPoolExecutor | None = None  # beside(): one thread of its own, not the pool's


def limit(threads: int | None) -> None:
    """At most ``threads`` per job from now on (None: as many as the CPUs allow): a service
    worker gives its share of the CPUs, as it gives llvmpipe, so that workers side by side
    do not oversubscribe the cores."""
    global _limit, _pool
    _limit = threads
    if _pool is not None:
        _pool.shutdown(wait=False)
        _pool = None


def thread_count() -> int:
    """Threads for one job: the CPUs this process may run on, at most ``MAX_THREADS`` and
    the :func:`limit`."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not on Linux
        cpus = os.cpu_count() or 1
    return max(1, min(MAX_THREADS, cpus, _limit or cpus))


def _executor() -> ThreadPoolExecutor:
    global _pool
    if _pool is None:
        _pool = ThreadPoolExecutor(max(1, thread_count() - 1), thread_name_prefix="inkmesh-vector")
    return _pool


def _forget_pool() -> None:
    """In a forked child: the parent's pool threads are not there, make a new pool on use."""
    global _pool, _beside
    _pool = None
    _beside = None


os.register_at_fork(after_in_child=_forget_pool)


def split(weight: NDArray[np.float64] | NDArray[np.int64], min_weight: float,
          parts: int | None = None) -> list[slice]:
    """Contiguous slices of ``weight`` (k,) of about equal sums, as many as ``parts``
    (default: :func:`thread_count`) allows with each at least ``min_weight``; one slice
    covering everything when the job is small."""
    total = float(weight.sum()) if len(weight) else 0.0
    n = min(parts if parts is not None else thread_count(), int(total // max(min_weight, 1e-9)), len(weight))
    if n <= 1:
        return [slice(0, len(weight))]
    cuts = np.searchsorted(np.cumsum(weight), total * np.arange(1, n) / n).tolist()
    bounds = [0, *(int(c) for c in cuts), len(weight)]
    return [slice(lo, hi) for lo, hi in zip(bounds[:-1], bounds[1:], strict=True) if hi > lo]


def map_parts(fn: Callable[[slice], T], parts: list[slice]) -> list[T]:
    """``[fn(p) for p in parts]``, the parts after the first on the pool's threads."""
    if len(parts) <= 1:
        return [fn(p) for p in parts]
    pending = [_executor().submit(fn, p) for p in parts[1:]]
    first = fn(parts[0])
    return [first, *(f.result() for f in pending)]


def run_each(calls: list[Callable[[], T]], weights: list[float], min_weight: float) -> list[T]:
    """``[call() for call in calls]``, the calls shared out between the calling thread and
    the pool's as each becomes free, heaviest first (``weights``, e.g. sizes); results in
    the order of ``calls``. In the calling thread alone when the weights sum to less than
    ``min_weight``: on small arrays numpy keeps the GIL, and two threads then take turns
    at the interpreter's switch interval (5 ms), slower than one."""
    if thread_count() <= 1 or len(calls) <= 1 or sum(weights) < min_weight:
        return [call() for call in calls]
    order = sorted(range(len(calls)), key=lambda i: -weights[i])
    results: list[T | None] = [None] * len(calls)
    queue = iter(order)
    lock = threading.Lock()

    def worker() -> None:
        while True:
            with lock:
                i = next(queue, None)
            if i is None:
                return
            results[i] = calls[i]()

    helpers = [_executor().submit(worker) for _ in range(thread_count() - 1)]
    worker()
    for helper in helpers:
        helper.result()
    return [r for r in results]  # type: ignore[misc]


def start(fn: Callable[[], T]) -> Future[T]:
    """``fn`` begun on the pool (run at once, here, when this process has one CPU): its
    result is the future's."""
    if thread_count() <= 1:
        done: Future[T] = Future()
        done.set_result(fn())
        return done
    return _executor().submit(fn)


class _WhenAsked(Future[T]):
    """A future whose ``fn`` runs in the thread that first asks for its result."""

    def __init__(self, fn: Callable[[], T]) -> None:
        super().__init__()
        self._fn = fn

    def result(self, timeout: float | None = None) -> T:
        if not self.done():
            try:
                self.set_result(self._fn())
            except BaseException as exc:
                self.set_exception(exc)
        return super().result(timeout)


def beside(fn: Callable[[], T]) -> Future[T]:
    """``fn`` begun on a thread of its own (not the pool's, so ``fn`` may share its own jobs
    out with :func:`map_parts` and :func:`run_each`), for the caller to do other work
    meanwhile: work that lets go of the GIL (a GL draw through ctypes) runs beside it. When
    this process has one CPU, ``fn`` runs in the caller's thread when it asks for the result
    (after its own work: what llvmpipe was given meanwhile still rasterises beside it)."""
    global _beside
    if thread_count() <= 1:
        return _WhenAsked(fn)
    if _beside is None:
        _beside = ThreadPoolExecutor(1, thread_name_prefix="inkmesh-beside")
    return _beside.submit(fn)

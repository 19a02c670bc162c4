"""Timestamps of one request at each hand-off between threads and processes, for
``bench/http_timeline.py``; nothing unless ``INKMESH_TIMELINE`` names a file.

Every process that imports this (the API process, each worker: ``spawn`` passes the
environment on) appends ``<event> <ns>`` lines to that one file, ``O_APPEND`` so that lines
of several processes never interleave mid-line. The clock is ``CLOCK_MONOTONIC``, the one
clock whose readings compare across processes on one machine (``time.monotonic_ns`` and
``perf_counter_ns`` need not). Off, :func:`stamp` is one test of a global.
"""

from __future__ import annotations

import os
import time

ENV = "INKMESH_TIMELINE"


def _open() -> int | None:
    path = os.environ.get(ENV)
    if not path:
        return None
    return os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_CLOEXEC, 0o600)


_fd = _open()


def stamp(event: str) -> None:
    """Record that ``event`` happens now (when timing is on)."""
    if _fd is not None:
        os.write(_fd, f"{event} {time.clock_gettime_ns(time.CLOCK_MONOTONIC)}\n".encode())

"""Which idle worker takes which waiting job: mesh affinity without starvation.

A worker is *overloaded* for a job when it is busy: the dispatcher never waits for a busy
worker that holds the mesh while another worker is idle. Among idle workers, one that holds
the job's mesh wins; otherwise the coldest (fewest meshes held, so warm caches elsewhere
survive). An idle worker may also take a later job whose mesh it holds, ahead of the oldest,
but the oldest job is passed over at most ``window`` times.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class IdleWorker:
    index: int
    held: frozenset[str]


def assign(waiting: Sequence[str], idle: Sequence[IdleWorker], *, window: int,
           head_skips: int) -> tuple[int, int] | None:
    """Pick ``(worker index, position in waiting)`` for the next dispatch, or None.

    Parameters
    ----------
    waiting : mesh ids of the waiting jobs, oldest first.
    idle : the workers free to take a job now.
    window : how many of the oldest jobs an affine match may look at.
    head_skips : how often the oldest job has been passed over already.
    """
    if not waiting or not idle:
        return None
    for worker in idle:
        if waiting[0] in worker.held:
            return worker.index, 0
    if head_skips < window:
        for position in range(1, min(window, len(waiting))):
            for worker in idle:
                if waiting[position] in worker.held:
                    return worker.index, position
    coldest = min(idle, key=lambda w: (len(w.held), w.index))
    return coldest.index, 0

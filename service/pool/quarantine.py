"""Poison jobs: a job that crashed two workers is refused for a while instead of run again.

A job's fingerprint is its kind, mesh id and canonical params (the resolved request as
JSON), so the same render asked again, by anyone, matches. Entries expire ``ttl_s`` seconds
after the second crash; at most :data:`MAX_ENTRIES` are held, the oldest dropped first, so
a client cannot grow it without bound by crashing workers with ever new params.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict

from service.pool.protocol import Job

MAX_ENTRIES = 10_000


def fingerprint(job: Job) -> str:
    """sha256 hex of the job's kind, mesh id and canonical params (not its fault or id)."""
    params = job.request.model_dump_json() if job.request is not None else ""
    return hashlib.sha256(f"{job.kind}\0{job.mesh_id}\0{params}".encode()).hexdigest()


class Quarantine:
    """Fingerprint -> expiry (seconds on the caller's clock)."""

    def __init__(self, ttl_s: float) -> None:
        self.ttl_s = ttl_s
        self._until: OrderedDict[str, float] = OrderedDict()  # oldest first

    def add(self, fp: str, now: float) -> None:
        if self.ttl_s <= 0:
            return
        self._until.pop(fp, None)
        self._until[fp] = now + self.ttl_s
        while len(self._until) > MAX_ENTRIES:
            self._until.popitem(last=False)

    def remaining(self, fp: str, now: float) -> float:
        """Seconds ``fp`` stays quarantined; 0 when it is not (an expired entry is dropped)."""
        until = self._until.get(fp)
        if until is None:
            return 0.0
        if until <= now:
            del self._until[fp]
            return 0.0
        return until - now

    def __len__(self) -> int:
        return len(self._until)

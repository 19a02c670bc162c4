"""DiskJobStore: records and results round trip, expire when read, expired ones are swept."""

from __future__ import annotations

import time
from pathlib import Path

from service.jobs import JobRecord
from service.jobs.disk import DiskJobStore


def test_records_and_results_round_trip_and_expire(tmp_path: Path) -> None:
    store = DiskJobStore(tmp_path)
    record = JobRecord(id="b" * 32, state="running", done=1, total=4, expires=time.time() + 60)
    store.put(record)
    assert store.get(record.id) == record and store.result(record.id) is None
    done = record.but(state="done", done=4, media_type="image/webp")
    store.put_result(done, b"RIFF")
    assert store.get(record.id) == done and store.result(record.id) == b"RIFF"
    assert store.get("c" * 32) is None
    old = JobRecord(id="d" * 32, state="done", done=1, total=1, expires=time.time() - 1)
    store.put_result(old, b"x")
    assert store.get(old.id) is None and not (tmp_path / f"{old.id}.out").exists(), "expired: gone when read"


def test_a_new_job_sweeps_the_expired_ones(tmp_path: Path) -> None:
    store = DiskJobStore(tmp_path)
    stale = JobRecord(id="e" * 32, state="done", done=1, total=1, expires=time.time() - 1)
    store.put_result(stale, b"x")
    store.put(JobRecord(id="f" * 32, state="queued", done=0, total=1, expires=time.time() + 60))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f" * 32 + ".job"]

"""The quarantine of poison jobs: fingerprints, expiry, the bound."""

from __future__ import annotations

import pytest

from api_schemas.request import RenderRequest
from service.pool import quarantine
from service.pool.protocol import Job
from service.pool.quarantine import Quarantine, fingerprint


def job(width: int = 64, fault: str | None = None, request_id: str | None = None) -> Job:
    request = RenderRequest.model_validate({"output": {"width": width}})
    return Job("render", "a" * 64, "obj", b"bytes", request, fault, request_id)


def test_the_fingerprint_is_the_mesh_and_params_not_the_fault_or_the_request_id() -> None:
    assert fingerprint(job()) == fingerprint(job(fault="crash", request_id="x"))
    assert fingerprint(job()) != fingerprint(job(width=65))
    assert fingerprint(job()) == fingerprint(job(width=64))


def test_an_entry_expires_after_its_ttl() -> None:
    q = Quarantine(ttl_s=10)
    q.add("f", now=100.0)
    assert q.remaining("f", now=105.0) == 5.0
    assert q.remaining("f", now=110.0) == 0.0 and len(q) == 0


def test_a_zero_ttl_quarantines_nothing() -> None:
    q = Quarantine(ttl_s=0)
    q.add("f", now=0.0)
    assert q.remaining("f", now=0.0) == 0.0


def test_the_oldest_entries_go_past_the_bound(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(quarantine, "MAX_ENTRIES", 3)
    q = Quarantine(ttl_s=60)
    for n in range(5):
        q.add(str(n), now=0.0)
    assert len(q) == 3 and q.remaining("0", now=1.0) == 0.0 and q.remaining("4", now=1.0) > 0

"""Asynchronous render jobs (``Prefer: respond-async``): their records and results, kept in
the mesh store's backend so any replica answers ``GET /v1/jobs/{id}``.

:class:`JobStore` is the interface; :func:`open_job_store` picks the backend the settings
name for meshes: a directory beside the disk mesh store, or the same Redis. A job and its
result expire ``INKMESH_JOB_TTL_S`` after it was accepted.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field, replace
from typing import Any, Protocol

from api_schemas.jobs import JobProgress, JobState, JobStatus
from service.settings import Settings


@dataclass(frozen=True)
class JobRecord:
    id: str
    state: JobState
    done: int
    total: int
    expires: float  # epoch seconds
    media_type: str | None = None
    headers: dict[str, str] = field(default_factory=dict)  # of the result (a sprite's frames)
    error: dict[str, Any] | None = None  # the problem+json body of a failed job
    space: str | None = None  # the API key that started it (its name): only that key sees it

    @property
    def finished(self) -> bool:
        return self.state in ("done", "failed", "cancelled")

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)

    @staticmethod
    def from_json(text: str | bytes) -> JobRecord:
        return JobRecord(**json.loads(text))

    def but(self, **changes: Any) -> JobRecord:
        return replace(self, **changes)

    def status(self) -> JobStatus:
        done = self.state == "done"
        return JobStatus(id=self.id, state=self.state, progress=JobProgress(done=self.done, total=self.total),
                         result=f"/v1/jobs/{self.id}/result" if done else None,
                         media_type=self.media_type if done else None, error=self.error,
                         expires_in_s=max(0, round(self.expires - time.time())))


class JobStore(Protocol):
    def put(self, record: JobRecord) -> None:
        """Write ``record`` (expiring at ``record.expires``)."""
        ...

    def get(self, job_id: str) -> JobRecord | None:
        """The record, or None (never created, or expired)."""
        ...

    def put_result(self, record: JobRecord, body: bytes) -> None:
        """Store the result's bytes, then ``record`` (its state ``done``)."""
        ...

    def result(self, job_id: str) -> bytes | None:
        ...

    def close(self) -> None:
        ...


def open_job_store(settings: Settings) -> JobStore:
    if settings.mesh_store == "disk":
        from service.jobs.disk import DiskJobStore

        return DiskJobStore(settings.store_dir / "jobs")
    from service.jobs.redis import RedisJobStore  # only deployments that use Redis import it

    return RedisJobStore(settings.mesh_store, retry_after_s=settings.retry_after_s)

"""Asynchronous jobs (``Prefer: respond-async``): what ``GET /v1/jobs/{id}`` answers."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from api_schemas.base import ResponseBody

JobState = Literal["queued", "running", "done", "failed", "cancelled"]


class JobProgress(ResponseBody):
    done: int = Field(description="Views (frames) rendered so far.")
    total: int = Field(description="Views (frames) the request renders.")


class JobStatus(ResponseBody):
    id: str = Field(description="The job's id (the last segment of its Location).")
    state: JobState = Field(description="`queued` → `running` → `done` | `failed`; `cancelled` after DELETE.")
    progress: JobProgress
    result: str | None = Field(None, description="`done`: the URL of the rendered bytes (GET it).")
    media_type: str | None = Field(None, description="`done`: the result's content type.")
    error: dict[str, Any] | None = Field(None, description="`failed`: the problem+json the synchronous "
                                         "request would have answered (its `status` included).")
    expires_in_s: int = Field(description="Seconds until the job and its result are dropped.")

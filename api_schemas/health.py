"""Response bodies of ``/healthz`` and ``/readyz``: the process, and each render worker."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from api_schemas.base import ResponseBody


class Health(ResponseBody):
    status: Literal["ok"] = "ok"


class WorkerState(ResponseBody):
    index: int
    state: Literal["starting", "ready", "busy", "restarting", "failed", "stopped"]
    renderer: str | None = Field(default=None, description="GL renderer string of its context.")
    restarts: int
    detail: str | None = Field(default=None, description="Why the last start failed, if it did.")


class Readiness(ResponseBody):
    status: Literal["ready", "starting"]
    renderer: str | None = Field(description="GL renderer string (the first warm worker's).")
    workers: list[WorkerState]

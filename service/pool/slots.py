"""The pool's bookkeeping: a job waiting or running (:class:`Pending`), a worker's seat
(:class:`Slot`), and how a worker's reply or exit reads as an error or a log line."""

from __future__ import annotations

import asyncio
import signal
from collections.abc import Callable
from dataclasses import dataclass

from renderer import errors as renderer_errors
from renderer.errors import InkmeshError, RenderError
from service.errors import NotFound, ServiceError
from service.logs import job_fields
from service.pool.process import WorkerProcess
from service.pool.protocol import Failed, Job, Reply


@dataclass(eq=False)
class Pending:
    job: Job
    future: asyncio.Future[Reply]
    load: Callable[[], bytes] | None
    enqueued: float
    timer: asyncio.TimerHandle | None = None
    crashes: int = 0  # workers this job has crashed so far
    progress: Callable[[int, int], None] | None = None  # (views done, total), on the loop


@dataclass(eq=False)
class Slot:
    index: int
    proc: WorkerProcess | None = None
    state: str = "starting"  # starting ready busy restarting failed stopped
    renderer: str | None = None
    restarts: int = 0
    failures: int = 0  # consecutive failed starts, for the backoff
    detail: str | None = None
    held: frozenset[str] = frozenset()
    current: Pending | None = None
    started: float = 0.0
    deadline: asyncio.TimerHandle | None = None
    kill_reason: str | None = None


def error_of(reply: Failed) -> Exception:
    """The exception a worker reported, rebuilt from its class name in renderer.errors (or
    NotFound: a stored mesh that left the store before the worker read it)."""
    if reply.error == "NotFound":
        return NotFound(reply.message)
    cls = getattr(renderer_errors, reply.error, None)
    if isinstance(cls, type) and issubclass(cls, InkmeshError) and not issubclass(cls, ServiceError):
        return cls(reply.message)
    return RenderError(reply.message)


def log_fields(pending: Pending | None, slot: Slot) -> dict[str, object]:
    """Log ``extra`` naming the job's request (these lines are written outside its task)."""
    if pending is None:
        return job_fields(None, None, slot.index)
    return job_fields(pending.job.request_id, pending.job.mesh_id, slot.index)


def describe_exit(exitcode: int | None) -> str:
    if exitcode is None:
        return "exit status unknown"
    if exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exit code {exitcode}"

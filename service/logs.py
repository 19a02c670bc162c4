"""Log lines that say which request they belong to, as text or one JSON object per line.

Each HTTP request gets a :class:`RequestContext` (its id, route, status, duration, mesh id,
key name), held in a context variable for the request's task and the threads it hands work
to; a worker process binds the context of the job it is running. :class:`ContextFilter`
copies the fields onto every record, unless the record brings its own (the pool logs about
a job from outside the request's task, with ``extra=job_fields(...)``), so every line of
a request, worker lines included, names its request id. ``INKMESH_LOG_FORMAT=json`` writes
each record as one JSON object; the API key itself is never a field, only its name.
"""

from __future__ import annotations

import json
import logging
import sys
import time
from contextvars import ContextVar
from dataclasses import dataclass
from typing import Any, Literal

LogFormat = Literal["text", "json"]
FIELDS = ("request_id", "route", "status", "duration_ms", "worker", "mesh_id", "key")
TEXT_FORMAT = "%(levelname)s:     %(name)s: %(message)s%(context)s"


@dataclass
class RequestContext:
    """What the log lines of one request (or one worker job) carry; filled in as it is known."""

    request_id: str
    route: str | None = None
    mesh_id: str | None = None
    key: str | None = None  # the API key's name, never the key
    status: int | None = None
    duration_ms: float | None = None
    worker: int | None = None


current: ContextVar[RequestContext | None] = ContextVar("inkmesh_request", default=None)


def bind(**fields: Any) -> None:
    """Set fields (``mesh_id``, ``key``, ...) of the current request's context, if any."""
    context = current.get()
    if context is not None:
        for name, value in fields.items():
            setattr(context, name, value)


def request_id() -> str | None:
    context = current.get()
    return None if context is None else context.request_id


class ContextFilter(logging.Filter):
    """Adds :data:`FIELDS` to each record from the current context (``worker`` fixed per process)."""

    def __init__(self, worker: int | None = None) -> None:
        super().__init__()
        self.worker = worker

    def filter(self, record: logging.LogRecord) -> bool:
        context = current.get()
        for name in FIELDS:
            if getattr(record, name, None) is None:
                value = getattr(context, name, None) if context is not None else None
                setattr(record, name, self.worker if name == "worker" and value is None else value)
        shown = [f"{name}={getattr(record, name)}" for name in ("request_id", "worker", "mesh_id", "key")
                 if getattr(record, name) is not None]
        record.context = f" [{' '.join(shown)}]" if shown else ""
        return True


class JsonFormatter(logging.Formatter):
    """One JSON object per record: time (UTC, ISO 8601), level, logger, message, the context
    fields that are set, and the traceback as ``exc_info`` text when there is one."""

    def format(self, record: logging.LogRecord) -> str:
        line: dict[str, Any] = {
            "time": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(record.created)) + f".{int(record.msecs):03d}Z",
            "level": record.levelname.lower(), "logger": record.name, "message": record.getMessage(),
        }
        for name in FIELDS:
            value = getattr(record, name, None)
            if value is not None:
                line[name] = value
        if record.exc_info:
            line["exc_info"] = self.formatException(record.exc_info)
        return json.dumps(line, ensure_ascii=True, default=str)


def configure(level: str, fmt: LogFormat, *, worker: int | None = None) -> None:
    """Route every logger (inkmesh's, uvicorn's) through one stderr handler in ``fmt``."""
    handler = logging.StreamHandler(sys.stderr)
    handler.addFilter(ContextFilter(worker))
    handler.setFormatter(JsonFormatter() if fmt == "json" else logging.Formatter(TEXT_FORMAT))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level.upper())
    for name in ("uvicorn", "uvicorn.error", "uvicorn.access"):
        logging.getLogger(name).handlers[:] = []
        logging.getLogger(name).propagate = True


def job_fields(request_id: str | None, mesh_id: str | None, worker: int | None) -> dict[str, Any]:
    """``extra=`` for a record about a job logged outside its request's task."""
    return {"request_id": request_id, "mesh_id": mesh_id, "worker": worker}

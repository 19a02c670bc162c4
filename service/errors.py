"""Errors the service itself raises, beside the renderer's tree (``renderer/errors.py``).

``service/http/problems.py`` alone turns every one of them into problem+json::

    InkmeshError                         (renderer.errors)
      MeshError            400
        UnsupportedFormat  415
      LimitExceeded        413
      RenderTimeout        504
      RenderError          500
      ServiceError
        NotFound           404  unknown mesh id or preset
        NotAcceptable      406  Accept names no format inkmesh writes
        InvalidParams      422  params failed a check of this server (or malformed JSON)
        Unavailable        503  queue full, no worker free in time, shutting down
          StoreUnavailable 503  the shared (Redis) mesh store is unreachable or full
        WorkerCrashed      500  the worker rendering this request died
"""

from __future__ import annotations

from typing import Any

from renderer.errors import InkmeshError


class ServiceError(InkmeshError):
    """Base of the errors raised by the HTTP layer and the worker pool."""


class NotFound(ServiceError):
    """No such mesh id or preset name."""


class NotAcceptable(ServiceError):
    """The Accept header allows no output format inkmesh produces."""


class InvalidParams(ServiceError):
    """Params the schema accepts but this request cannot use; ``errors`` as pydantic's."""

    def __init__(self, message: str, errors: list[dict[str, Any]]) -> None:
        super().__init__(message)
        self.errors = errors


class Unavailable(ServiceError):
    """No capacity now; ``retry_after_s`` tells the client when to try again."""

    def __init__(self, message: str, *, retry_after_s: int) -> None:
        super().__init__(message)
        self.retry_after_s = retry_after_s


class StoreUnavailable(Unavailable):
    """The shared mesh store cannot be reached or refuses the write (503, Retry-After)."""


class WorkerCrashed(ServiceError):
    """The worker process died while handling this request; it has been replaced."""

"""The service's exceptions, and the one drawing of inkmesh's whole error tree.

The renderer raises its own classes (``renderer/errors.py``); the HTTP layer and the worker
pool raise the :class:`ServiceError` branch defined here. Each class answers with one HTTP
status, as ``service/http/problems.py`` maps it to problem+json (a test holds this drawing
to that table)::

    InkmeshError                 renderer.errors
      MeshError            400   bad mesh: empty, unparsable, NaN/inf, no faces, bad indices
        UnsupportedFormat  415   a format inkmesh does not read; a compressed request body
      LimitExceeded        413   over a configured limit: upload bytes, faces, store, memory
      CameraError          422   a camera that sees nothing (eye at the target, overflow)
      RenderTimeout        504   a render overran INKMESH_RENDER_TIMEOUT_S
      RenderError          500   the GL side failed (context, driver)
        ShaderError        500   a shader failed to load, include or compile
      ServiceError         500   service.errors (this module)
        Unauthorized       401   no API key, or not a valid one (INKMESH_API_KEYS_FILE)
        NotFound           404   unknown mesh id, preset, sample or job
        JobNotDone         409   the result of a job that has not finished (or failed)
        RateLimited        429   over the caller's request budget or render cap
        NotAcceptable      406   Accept names no format inkmesh writes
        InvalidParams      422   params failed a check of this server (or malformed JSON)
        Unavailable        503   queue full, no worker free in time, shutting down
          StoreUnavailable 503   the shared (Redis) mesh store is unreachable or full
        WorkerCrashed      500   the request crashed two workers, or is quarantined

Messages say what to change; a 503 carries ``retry_after_s`` (also the Retry-After header).
"""

from __future__ import annotations

from typing import Any

from renderer.errors import InkmeshError


class ServiceError(InkmeshError):
    """Base of the errors raised by the HTTP layer and the worker pool."""


class Unauthorized(ServiceError):
    """No API key where one is needed, or a key not in the keys file (401, WWW-Authenticate)."""

    def __init__(self, message: str, *, invalid: bool) -> None:
        super().__init__(message)
        self.invalid = invalid


class NotFound(ServiceError):
    """No such mesh id, preset name or sample."""


class RateLimited(ServiceError):
    """Over the caller's request budget or concurrent-render cap (429, Retry-After and the
    RateLimit headers in ``headers``)."""

    def __init__(self, message: str, *, retry_after_s: int, headers: dict[str, str]) -> None:
        super().__init__(message)
        self.retry_after_s = retry_after_s
        self.headers = headers


class JobNotDone(ServiceError):
    """The result of an async job asked for before it is done (or of a failed job)."""


class NotAcceptable(ServiceError):
    """The Accept header allows no output format inkmesh produces."""


class InvalidParams(ServiceError):
    """Params the schema accepts but this request cannot use; ``errors`` as pydantic's."""

    def __init__(self, message: str, errors: list[dict[str, Any]]) -> None:
        super().__init__(message)
        self.errors = errors


class Unavailable(ServiceError):
    """No capacity now; ``retry_after_s`` (int, seconds) tells the client when to try again."""

    def __init__(self, message: str, *, retry_after_s: int) -> None:
        super().__init__(message)
        self.retry_after_s = retry_after_s


class StoreUnavailable(Unavailable):
    """The shared mesh store cannot be reached or refuses the write (503, Retry-After)."""


class WorkerCrashed(ServiceError):
    """This request's job crashed two worker processes (both replaced; the first crash was
    retried), or it is quarantined after doing so (INKMESH_POISON_TTL_S)."""

"""The one place exceptions become HTTP: RFC 9457 problem+json, never a stack trace.

Every class of the error tree (drawn in ``service/errors.py``) gets a stable ``type`` URN,
a title and a status from :data:`KINDS`; the exception's message is the ``detail`` (it says
what to fix), ``request_id`` the id of the request (``X-Request-ID``). Anything unexpected is a bare 500 whose detail points at the server log; the
traceback goes to the log only.
"""

from __future__ import annotations

import json
import logging
import re
from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException

from renderer.errors import (
    CameraError,
    InkmeshError,
    LimitExceeded,
    MeshError,
    RenderError,
    RenderTimeout,
    ShaderError,
    UnsupportedFormat,
)
from renderer.mesh import supported_formats
from service.errors import (
    InvalidParams,
    JobNotDone,
    NotAcceptable,
    NotFound,
    RateLimited,
    ServiceError,
    Unauthorized,
    Unavailable,
    WorkerCrashed,
)
from service.logs import request_id

log = logging.getLogger("inkmesh.service")
PROBLEM_JSON = "application/problem+json"


@dataclass(frozen=True)
class Kind:
    status: int
    slug: str
    title: str


# most specific first: the first isinstance match wins
KINDS: tuple[tuple[type[Exception], Kind], ...] = (
    (UnsupportedFormat, Kind(415, "unsupported-format", "Unsupported mesh format")),
    (MeshError, Kind(400, "invalid-mesh", "Invalid mesh")),
    (LimitExceeded, Kind(413, "limit-exceeded", "Over a limit")),
    (CameraError, Kind(422, "invalid-params", "Invalid parameters")),
    (RenderTimeout, Kind(504, "render-timeout", "Render deadline exceeded")),
    (ShaderError, Kind(500, "shader-error", "Shader failure")),
    (RenderError, Kind(500, "render-failed", "Render failed")),
    (Unauthorized, Kind(401, "unauthorized", "API key needed")),
    (NotFound, Kind(404, "not-found", "Not found")),
    (RateLimited, Kind(429, "rate-limited", "Too many requests")),
    (JobNotDone, Kind(409, "job-not-done", "Job not done")),
    (NotAcceptable, Kind(406, "not-acceptable", "No acceptable output format")),
    (InvalidParams, Kind(422, "invalid-params", "Invalid parameters")),
    (Unavailable, Kind(503, "unavailable", "Service busy")),
    (WorkerCrashed, Kind(500, "worker-crashed", "Render crashed")),
    (ServiceError, Kind(500, "internal", "Internal error")),
    (InkmeshError, Kind(500, "internal", "Internal error")),
)
INTERNAL = Kind(500, "internal", "Internal error")


def kind_of(exc: BaseException) -> Kind:
    for cls, kind in KINDS:
        if isinstance(exc, cls):
            return kind
    return INTERNAL


class ProblemResponse(JSONResponse):
    """JSON escaped to ASCII: a field path may echo a client's key holding a lone surrogate
    (``"\\ud800"`` is valid JSON), which UTF-8 cannot encode."""

    media_type = PROBLEM_JSON

    def render(self, content: Any) -> bytes:
        return json.dumps(content, ensure_ascii=True, allow_nan=False, separators=(",", ":")).encode("ascii")


def problem(status: int, slug: str, title: str, detail: str, instance: str, *,
            headers: dict[str, str] | None = None, **extra: Any) -> JSONResponse:
    body = {"type": f"urn:inkmesh:problem:{slug}", "title": title, "status": status,
            "detail": detail, "instance": instance, "request_id": request_id(), **extra}
    return ProblemResponse(body, status_code=status, headers=headers)


def problem_for(exc: Exception, instance: str) -> JSONResponse:
    """The problem+json response for one of inkmesh's exceptions."""
    kind = kind_of(exc)
    extra: dict[str, Any] = {}
    headers: dict[str, str] = {}
    if isinstance(exc, UnsupportedFormat):
        extra["supported_formats"] = list(supported_formats())
    if isinstance(exc, InvalidParams):
        extra["errors"] = exc.errors
    if isinstance(exc, CameraError):  # found by the worker, with the mesh: no form/body prefix known
        extra["errors"] = [{"loc": ["camera"], "msg": str(exc), "type": "value_error"}]
    if isinstance(exc, Unauthorized):
        headers["WWW-Authenticate"] = 'Bearer realm="inkmesh"' + (', error="invalid_token"' if exc.invalid else "")
    if isinstance(exc, RateLimited):
        headers.update(exc.headers)
        headers["Retry-After"] = str(exc.retry_after_s)
        extra["retry_after_s"] = exc.retry_after_s
    if isinstance(exc, Unavailable):
        headers["Retry-After"] = str(exc.retry_after_s)
        extra["retry_after_s"] = exc.retry_after_s
    detail = str(exc) or kind.title
    return problem(kind.status, kind.slug, kind.title, detail, instance, headers=headers, **extra)


def field_errors(errors: Any, prefix: tuple[str | int, ...] = ()) -> list[dict[str, Any]]:
    """pydantic's errors as ``{loc, msg, type}``, ``loc`` prefixed (e.g. with ``"params"``)."""
    return [{"loc": [*prefix, *e.get("loc", ())], "msg": str(e.get("msg", "")),
             "type": str(e.get("type", ""))} for e in errors]


def summarize(errors: list[dict[str, Any]]) -> str:
    parts = [".".join(str(p) for p in e["loc"]) + ": " + e["msg"] for e in errors[:5]]
    more = f" (and {len(errors) - 5} more)" if len(errors) > 5 else ""
    return "; ".join(parts) + more


async def _inkmesh(request: Request, exc: Exception) -> JSONResponse:
    if kind_of(exc).status >= 500:
        log.warning("%s %s failed: %s: %s", request.method, request.url.path, type(exc).__name__, exc)
    return problem_for(exc, request.url.path)


async def _validation(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    errors = field_errors(exc.errors())
    return problem(422, "invalid-params", "Invalid parameters", summarize(errors),
                   request.url.path, errors=errors)


async def _http(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, HTTPException)
    detail = exc.detail if isinstance(exc.detail, str) else str(exc.detail)
    if exc.status_code == 404 and detail == "Not Found":
        detail = f"no route {request.url.path!r}; see /docs for the API"
    title = {404: "Not found", 405: "Method not allowed", 400: "Bad request"}.get(exc.status_code, "HTTP error")
    headers = dict(exc.headers or {})
    if exc.status_code == 405:
        headers["Allow"] = _allowed_methods(request, headers.get("Allow", ""))
    return problem(exc.status_code, "http-" + str(exc.status_code), title, detail,
                   request.url.path, headers=headers)


def _allowed_methods(request: Request, fallback: str) -> str:
    """Every documented method of the request's path: Starlette's 405 names only the first
    matching route's (``GET`` where ``GET`` and ``DELETE`` share a path)."""
    methods: set[str] = set()
    for template, item in request.app.openapi().get("paths", {}).items():
        pattern = re.sub(r"\\\{[^/]*?\\\}", "[^/]+", re.escape(template))
        if re.fullmatch(pattern, request.url.path):
            methods |= {method.upper() for method in item}
    return ", ".join(sorted(methods)) or fallback


def unexpected(method: str, path: str, exc: Exception) -> JSONResponse:
    """The bare 500 for a bug: the traceback to the log (with the request id), none to the client."""
    log.error("%s %s: unexpected %s", method, path, type(exc).__name__, exc_info=exc)
    return problem(500, "internal", "Internal error",
                   "the server hit an unexpected error; it is logged on the server side "
                   f"(request id {request_id()})", path)


async def _unexpected(request: Request, exc: Exception) -> JSONResponse:
    return unexpected(request.method, request.url.path, exc)


def install(app: FastAPI) -> None:
    """Register the handlers on ``app``."""
    app.add_exception_handler(InkmeshError, _inkmesh)
    app.add_exception_handler(RequestValidationError, _validation)
    app.add_exception_handler(HTTPException, _http)
    app.add_exception_handler(Exception, _unexpected)

"""API keys on ``/v1/*`` (and ``/metrics`` with INKMESH_METRICS_AUTH): 401 without a valid one.

The key comes as ``Authorization: Bearer <key>`` or ``X-API-Key: <key>``. Missing or not in
the :class:`~service.keys.KeyRing`: a 401 problem+json with ``WWW-Authenticate: Bearer``
(RFC 6750; ``error="invalid_token"`` for a wrong key), before the body is read. A valid key
is put on the request (``request.state.api_key``, read by :mod:`service.deps`) and its name
into the request's log context. ``/healthz``, ``/readyz``, the web front end and its
samples stay open, so probes and the page that asks for the key work without one.
"""

from __future__ import annotations

from starlette.types import ASGIApp, Receive, Scope, Send

from service.errors import Unauthorized
from service.http.middleware.base import HttpMiddleware
from service.http.problems import problem_for
from service.keys import KeyRing
from service.logs import bind
from service.metrics import Metrics


def presented_key(headers: list[tuple[bytes, bytes]]) -> str | None:
    for name, value in headers:
        if name == b"authorization":
            scheme, _, token = value.decode("latin-1").partition(" ")
            if scheme.lower() == "bearer" and token.strip():
                return token.strip()
        elif name == b"x-api-key" and value.strip():
            return value.decode("latin-1").strip()
    return None


class ApiKeys(HttpMiddleware):
    def __init__(self, app: ASGIApp, *, keys: KeyRing, metrics_auth: bool, metrics: Metrics) -> None:
        super().__init__(app)
        self.keys = keys
        self.metrics_auth = metrics_auth
        self.metrics = metrics

    def protects(self, path: str) -> bool:
        return path == "/v1" or path.startswith("/v1/") or (self.metrics_auth and path == "/metrics")

    async def http(self, scope: Scope, receive: Receive, send: Send) -> None:
        if not self.protects(scope.get("path", "")):
            await self.app(scope, receive, send)
            return
        presented = presented_key(scope["headers"])
        key = self.keys.identify(presented) if presented is not None else None
        if key is None:
            reason = "missing" if presented is None else "invalid"
            self.metrics.auth_failures.labels(reason).inc()
            error = Unauthorized(
                "this service needs an API key: send `Authorization: Bearer <key>` or `X-API-Key: <key>`"
                if presented is None else
                "the API key is not valid (unknown, mistyped or revoked); check it, or ask the operator for one",
                invalid=presented is not None)
            await problem_for(error, scope.get("path", ""))(scope, receive, send)
            return
        scope.setdefault("state", {})["api_key"] = key
        bind(key=key.name)
        await self.app(scope, receive, send)

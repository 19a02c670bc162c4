"""Per-caller limits on ``/v1/*``: a request budget every request draws from (reads
included), and a cap on renders and uploads in flight; over either, a 429 problem+json
with ``Retry-After`` and the IETF ``RateLimit-Policy``/``RateLimit`` headers
(:mod:`service.ratelimit.policy`).

The caller is the API key (its name; set by :mod:`.api_keys`, which runs first), or, with
keys off, the client address (what the connection says: behind a proxy, set uvicorn's
``--forwarded-allow-ips`` or rate-limit at the proxy). A request within its budget gets the
two headers too, so a client can pace itself.
"""

from __future__ import annotations

from starlette.datastructures import MutableHeaders
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.errors import RateLimited
from service.http.middleware.base import HttpMiddleware
from service.http.problems import problem_for
from service.keys import ApiKey
from service.metrics import Metrics
from service.ratelimit.limiter import Limiter
from service.ratelimit.policy import concurrency_headers, policy_for, request_headers
from service.settings import Settings


def runs_a_job(method: str, path: str) -> bool:
    """POST /v1/render, POST /v1/meshes and POST /v1/meshes/{id}/render hold a worker."""
    return method == "POST" and (path in ("/v1/render", "/v1/meshes") or
                                 (path.startswith("/v1/meshes/") and path.endswith("/render")))


class RateLimits(HttpMiddleware):
    def __init__(self, app: ASGIApp, *, limiter: Limiter, settings: Settings, metrics: Metrics) -> None:
        super().__init__(app)
        self.limiter = limiter
        self.settings = settings
        self.metrics = metrics

    async def http(self, scope: Scope, receive: Receive, send: Send) -> None:
        path = scope.get("path", "")
        key = scope.get("state", {}).get("api_key")
        key = key if isinstance(key, ApiKey) else None
        policy = policy_for(key, self.settings)
        if not (path == "/v1" or path.startswith("/v1/")) or not policy.limited:
            await self.app(scope, receive, send)
            return
        client = scope.get("client")
        caller = f"key:{key.name}" if key is not None else f"addr:{client[0] if client else 'unknown'}"
        headers: dict[str, str] = {}
        if policy.rate_per_s is not None:
            draw = await self.limiter.draw(caller, policy)
            headers = request_headers(policy, draw.remaining, draw.reset_s)
            if not draw.allowed:
                self.metrics.rate_limited.labels("requests").inc()
                await self._refuse(scope, receive, send, RateLimited(
                    f"over this caller's request budget: {policy.burst} requests per {policy.window_s} s "
                    f"({policy.rate_per_s:g}/s sustained); retry in {draw.reset_s} s, or pace requests by "
                    "the RateLimit header", retry_after_s=draw.reset_s, headers=headers))
                return

        async def sending(message: Message) -> None:
            if message["type"] == "http.response.start" and headers:
                out = MutableHeaders(scope=message)
                for name, value in headers.items():
                    out.setdefault(name, value)
            await send(message)

        if policy.max_concurrent is None or not runs_a_job(scope.get("method", ""), path):
            await self.app(scope, receive, sending)
            return
        async with self.limiter.render_slot(caller, policy.max_concurrent) as taken:
            if not taken:
                self.metrics.rate_limited.labels("renders").inc()
                await self._refuse(scope, receive, send, RateLimited(
                    f"this caller already has {policy.max_concurrent} renders or uploads in flight, its cap; "
                    "wait for one to finish", retry_after_s=1, headers=concurrency_headers(policy)))
                return
            await self.app(scope, receive, sending)

    async def _refuse(self, scope: Scope, receive: Receive, send: Send, error: RateLimited) -> None:
        await problem_for(error, scope.get("path", ""))(scope, receive, send)

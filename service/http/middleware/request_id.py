"""Give every request an id, echo it, log the request, and answer any unexpected error.

``X-Request-ID`` from the client is kept when it is 1-128 characters of ``A-Z a-z 0-9 . _ :
-`` (what proxies and tracing systems send); otherwise, or when absent, a new one (32 hex
digits) is made. The id goes back on every response (``X-Request-ID``), into every
problem+json (``request_id``, see :mod:`service.http.problems`) and, through
:mod:`service.logs`, into every log line of the request; one ``inkmesh.access`` line per
request gives route, status and duration.

This is the outermost middleware, so an exception no inner layer handled is answered here,
as the 500 problem+json of :mod:`service.http.problems`, id and header included.
"""

from __future__ import annotations

import logging
import re
import time
import uuid

from starlette.datastructures import MutableHeaders
from starlette.types import Message, Receive, Scope, Send

from service.http.middleware.base import HttpMiddleware
from service.http.problems import unexpected
from service.logs import RequestContext, current
from service.timeline import stamp

HEADER = "X-Request-ID"
_VALID = re.compile(r"[A-Za-z0-9._:-]{1,128}")
access = logging.getLogger("inkmesh.access")


def accepted_id(value: str | None) -> str:
    """``value`` when it is a sane request id, else a fresh one."""
    if value is not None and _VALID.fullmatch(value):
        return value
    return uuid.uuid4().hex


class RequestId(HttpMiddleware):
    async def http(self, scope: Scope, receive: Receive, send: Send) -> None:
        stamp("api.in")
        sent = None
        for name, value in scope["headers"]:
            if name == b"x-request-id":
                sent = value.decode("latin-1")
        context = RequestContext(accepted_id(sent))
        token = current.set(context)
        started = time.perf_counter()
        status = 500
        response_started = False

        async def sending(message: Message) -> None:
            nonlocal status, response_started
            if message["type"] == "http.response.start":
                status, response_started = int(message["status"]), True
                MutableHeaders(scope=message)[HEADER] = context.request_id
            elif message["type"] == "http.response.body":
                stamp("api.body")
            await send(message)
            if message["type"] == "http.response.body":
                stamp("api.sent")

        try:
            await self.app(scope, receive, sending)
        except Exception as exc:
            if response_started:
                raise
            await unexpected(scope.get("method", ""), scope.get("path", ""), exc)(scope, receive, sending)
        finally:
            route = scope.get("route")
            context.route = getattr(route, "path", None) or scope.get("path", "")
            context.status = status
            context.duration_ms = round((time.perf_counter() - started) * 1000, 1)
            access.info("%s %s %d %.1f ms", scope.get("method", ""), scope.get("path", ""), status,
                        context.duration_ms)
            current.reset(token)

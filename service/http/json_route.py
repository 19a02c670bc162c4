"""A route class whose JSON request bodies pass :func:`~service.http.json_guard.check_json`
before FastAPI parses them: a hostile body (nested thousands deep, a number of thousands of
digits, bytes that are not UTF-8) is a 422 naming the bound, not the parser's
``RecursionError`` or FastAPI's bare "There was an error parsing the body".

The guard reads the body once; Starlette keeps it on the request, so FastAPI's own read that
follows costs nothing.
"""

from __future__ import annotations

import email.message
from collections.abc import Callable, Coroutine
from typing import Any

from fastapi import Request, Response
from fastapi.routing import APIRoute

from service.http.json_guard import check_json


def is_json(content_type: str | None) -> bool:
    """FastAPI's rule: no Content-Type, or ``application/json`` / ``application/*+json``."""
    if not content_type:
        return True
    message = email.message.Message()
    message["content-type"] = content_type
    subtype = message.get_content_subtype()
    return message.get_content_maintype() == "application" and (subtype == "json" or subtype.endswith("+json"))


class JsonGuardedRoute(APIRoute):
    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        handler = super().get_route_handler()

        async def guarded(request: Request) -> Response:
            if request.method in ("POST", "PUT", "PATCH") and is_json(request.headers.get("content-type")):
                body = await request.body()
                if body:
                    check_json(body, ("body",))
            return await handler(request)

        return guarded

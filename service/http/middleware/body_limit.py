"""Refuse request bodies over the upload limit while they stream in, and compressed ones.

A declared Content-Length over the limit is answered 413 before a byte is read; a chunked
body is counted as it arrives and cut off at the limit. A ``Content-Encoding`` other than
identity is refused (415): the service never inflates what a client sends, so a gzip bomb
cannot expand here.
"""

from __future__ import annotations

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from renderer.errors import LimitExceeded, UnsupportedFormat
from service.http.middleware.base import HttpMiddleware
from service.http.problems import problem_for


class BodyLimit(HttpMiddleware):
    def __init__(self, app: ASGIApp, *, max_bytes: int) -> None:
        super().__init__(app)
        self.max_bytes = max_bytes

    async def http(self, scope: Scope, receive: Receive, send: Send) -> None:
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        encoding = headers.get("content-encoding", "identity").strip().lower()
        refusal: Exception | None = None
        if encoding not in ("", "identity"):
            refusal = UnsupportedFormat(f"request bodies with Content-Encoding {encoding!r} are not "
                                        "accepted; send the mesh uncompressed")
        length = headers.get("content-length", "")
        if refusal is None and length.isdigit() and int(length) > self.max_bytes:
            refusal = self._too_large(int(length))
        if refusal is not None:
            await problem_for(refusal, scope.get("path", ""))(scope, receive, send)
            return
        received = 0
        exceeded = False

        async def counted() -> Message:
            nonlocal received, exceeded
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    exceeded = True
                    raise self._too_large(None)
            return message

        async def sending(message: Message) -> None:
            # FastAPI turns any error while it parses a form into its own 400: answer the
            # 413 instead, whatever the app made of the cut-off body
            if not exceeded:
                await send(message)
            elif message["type"] == "http.response.start":
                await problem_for(self._too_large(None), scope.get("path", ""))(scope, receive, send)

        await self.app(scope, counted, sending)

    def _too_large(self, length: int | None) -> LimitExceeded:
        size = f"{length:,} bytes" if length is not None else "over the limit"
        return LimitExceeded(f"request body is {size}; the upload limit is {self.max_bytes:,} "
                             "bytes (INKMESH_MAX_UPLOAD_BYTES)")

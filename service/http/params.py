"""Turning what a client sent into a RenderRequest this server will run.

The ``params`` form part is JSON, bounded before it is parsed (:mod:`.json_guard`); its preset is merged by RenderRequest's own validator.
Then the ``Accept`` header picks the format when the request does not, and the server's
output-size limits apply. Every failure is an :class:`InvalidParams` (422) with
pydantic-style field paths.
"""

from __future__ import annotations

from typing import Any

from pydantic import ValidationError

from api_schemas.request import RenderRequest
from renderer.errors import LimitExceeded
from service.errors import InvalidParams, NotAcceptable
from service.http.json_guard import loads
from service.http.problems import field_errors, summarize
from service.settings import Settings

MEDIA_TYPES = {"png": "image/png", "svg": "image/svg+xml"}


def parse_params(text: str | None) -> RenderRequest:
    """The ``params`` part (JSON object, or absent for all defaults) as a RenderRequest."""
    if text is None or not text.strip():
        return RenderRequest.model_validate({})
    data: Any = loads(text, ("params",))
    if not isinstance(data, dict):
        errors = [{"loc": ["params"], "msg": f"must be a JSON object (a RenderRequest), not {type(data).__name__}",
                   "type": "model_type"}]
        raise InvalidParams(summarize(errors), errors)
    try:
        return RenderRequest.model_validate(data)
    except ValidationError as exc:
        errors = field_errors(exc.errors(include_url=False, include_input=False), ("params",))
        raise InvalidParams(summarize(errors), errors) from exc


def finalize(request: RenderRequest, *, accept: str | None, settings: Settings,
             loc: tuple[str, ...]) -> RenderRequest:
    """Apply ``Accept`` (when ``output.format`` was not given) and the size limits: each
    side (422) and the request's total pixels over all its views (413)."""
    if "format" not in request.output.model_fields_set:
        fmt = negotiate(accept)
        if fmt != request.output.format:
            output = request.output.model_copy(update={"format": fmt})
            request = request.model_copy(update={"output": output})
    errors = [
        {"loc": [*loc, "output", side], "msg": f"Input should be less than or equal to {limit} "
         f"(this server's INKMESH_MAX_{side.upper()})", "type": "less_than_equal"}
        for side, value, limit in (("width", request.output.width, settings.max_width),
                                   ("height", request.output.height, settings.max_height))
        if value > limit
    ]
    if errors:
        raise InvalidParams(summarize(errors), errors)
    o, frames = request.output, request.frames
    pixels = o.width * o.height * frames
    if pixels > settings.max_request_pixels:
        raise LimitExceeded(
            f"this request renders {pixels:,} pixels ({frames} view{'s' if frames > 1 else ''} of "
            f"{o.width}x{o.height}), over this server's INKMESH_MAX_REQUEST_PIXELS "
            f"({settings.max_request_pixels:,}); render fewer or smaller views")
    return request


def negotiate(accept: str | None) -> str:
    """``png`` or ``svg`` from an Accept header (png unless svg is preferred)."""
    if not accept or not accept.strip():
        return "png"
    q = {"png": 0.0, "svg": 0.0}
    for item in accept.split(","):
        media, _, rest = item.strip().partition(";")
        media = media.strip().lower()
        weight = 1.0
        for param in rest.split(";"):
            key, _, value = param.strip().partition("=")
            if key.strip() == "q":
                try:
                    weight = float(value)
                except ValueError:
                    weight = 0.0
        for fmt, name in MEDIA_TYPES.items():
            if media in (name, "image/*", "*/*"):
                exact = media == name
                q[fmt] = max(q[fmt], weight + (0.001 if exact else 0.0))  # exact beats wildcard
    if q["svg"] > q["png"]:
        return "svg"
    if q["png"] > 0:
        return "png"
    raise NotAcceptable(f"Accept {accept!r} allows neither image/png nor image/svg+xml, the "
                        "formats inkmesh renders; accept one of them or set output.format")

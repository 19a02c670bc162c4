"""Error bodies: RFC 9457 problem details (``application/problem+json``), one per shape.

Every error response is a :class:`Problem`; a 422 adds ``errors``, a 415 the formats read,
a 503 when to retry. ``service/http/problems.py`` writes them.
"""

from __future__ import annotations

from pydantic import ConfigDict, Field

from api_schemas.base import ResponseBody


class Problem(ResponseBody):
    """RFC 9457 problem details (``application/problem+json``)."""

    model_config = ConfigDict(extra="allow", frozen=True)

    type: str = Field(description="URI naming the kind of problem.", examples=["urn:inkmesh:problem:invalid-mesh"])
    title: str = Field(description="Short summary of the kind of problem.")
    status: int = Field(description="The HTTP status code.")
    detail: str = Field(description="What went wrong with this request and what to change.")
    instance: str = Field(description="The request path.")
    request_id: str | None = Field(None, description="The request's id, as in the X-Request-ID response header "
                                   "(the one the client sent, when valid); server logs carry it too.")


class FieldError(ResponseBody):
    loc: list[str | int] = Field(description="Path of the offending field, e.g. [\"params\", \"output\", \"width\"].")
    msg: str
    type: str


class ValidationProblem(Problem):
    """A 422: ``errors`` lists each invalid field, with pydantic's location and reason."""

    errors: list[FieldError]


class UnsupportedFormatProblem(Problem):
    """A 415: the formats this server reads."""

    supported_formats: list[str] = Field(description="Mesh formats accepted, e.g. [\"obj\", \"stl\"].")


class UnavailableProblem(Problem):
    """A 503: no capacity now; retry after ``retry_after_s`` (also the Retry-After header)."""

    retry_after_s: int = Field(description="Seconds to wait before retrying.")


class RateLimitedProblem(Problem):
    """A 429: over the caller's request budget or render cap; retry after ``retry_after_s``
    (also the Retry-After header; RateLimit-Policy and RateLimit say the budget)."""

    retry_after_s: int = Field(description="Seconds to wait before retrying.")

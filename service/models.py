"""Response bodies of the service that are not RenderRequests: mesh info, health, problems."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field


class _Out(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class MeshStats(_Out):
    """What a worker found when it parsed a mesh (after merging vertices by position)."""

    vertices: int = Field(description="Unique vertex positions.")
    faces: int = Field(description="Triangles, degenerate ones dropped.")
    bounds: list[list[float]] = Field(description="[[min x, y, z], [max x, y, z]], mesh units.")
    boundary_edges: int = Field(description="Edges with one face.")
    non_manifold_edges: int = Field(description="Edges with more than two faces.")
    crease_edges: int = Field(description="Manifold edges sharper than the default crease angle (60°).")
    watertight: bool = Field(description="No boundary and no non-manifold edge.")


class MeshInfo(MeshStats):
    """A stored mesh: its id (the content hash) and its stats."""

    id: str = Field(description="sha256 hex of the format name and the file bytes.",
                    pattern="^[0-9a-f]{64}$")
    format: str = Field(description="Mesh format, from the file name (or the `format` field).")
    bytes: int = Field(description="Size of the uploaded file.")


class Problem(_Out):
    """RFC 9457 problem details (``application/problem+json``)."""

    model_config = ConfigDict(extra="allow", frozen=True)

    type: str = Field(description="URI naming the kind of problem.", examples=["urn:inkmesh:problem:invalid-mesh"])
    title: str = Field(description="Short summary of the kind of problem.")
    status: int = Field(description="The HTTP status code.")
    detail: str = Field(description="What went wrong with this request and what to change.")
    instance: str = Field(description="The request path.")


class FieldError(_Out):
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


class Health(_Out):
    status: Literal["ok"] = "ok"


class WorkerState(_Out):
    index: int
    state: Literal["starting", "ready", "busy", "restarting", "failed", "stopped"]
    renderer: str | None = Field(default=None, description="GL renderer string of its context.")
    restarts: int
    detail: str | None = Field(default=None, description="Why the last start failed, if it did.")


class Readiness(_Out):
    status: Literal["ready", "starting"]
    renderer: str | None = Field(description="GL renderer string (the first warm worker's).")
    workers: list[WorkerState]


def problem_example(status: int, slug: str, title: str, detail: str, **extra: Any) -> dict[str, Any]:
    """A problem body for OpenAPI examples."""
    return {"type": f"urn:inkmesh:problem:{slug}", "title": title, "status": status,
            "detail": detail, "instance": "/v1/render", **extra}

"""Image responses: bytes from a worker plus the caching and provenance headers."""

from __future__ import annotations

import hashlib

from fastapi import Response

from api_schemas.request import RenderRequest
from renderer.mesh import content_hash
from service.protocol import Rendered
from service.version import package_version

RENDERER_HEADER = "X-Inkmesh-Renderer"


def mesh_id_of(fmt: str, data: bytes) -> str:
    """The mesh id: :func:`renderer.mesh.content_hash` (= ``Mesh.content_hash``)."""
    return content_hash(data, fmt)


def etag_of(mesh_id: str, request: RenderRequest) -> str:
    """A weak ETag from the mesh, the resolved request and inkmesh's version.

    Weak: the same request gives the same bytes on one GL driver, but another driver
    (llvmpipe vs. a GPU) may differ in a few pixels: equivalent, not byte-identical.
    """
    canonical = request.model_dump_json()
    digest = hashlib.sha256(f"{mesh_id}\0{canonical}\0{package_version()}".encode()).hexdigest()[:32]
    return f'W/"{digest}"'


def matches(if_none_match: str | None, etag: str) -> bool:
    if not if_none_match:
        return False
    tags = [t.strip() for t in if_none_match.split(",")]
    opaque = etag.removeprefix("W/")
    return "*" in tags or any(t.removeprefix("W/") == opaque for t in tags)


def cache_headers(etag: str, max_age_s: int) -> dict[str, str]:
    return {"ETag": etag, "Cache-Control": f"public, max-age={max_age_s}", "Vary": "Accept"}


def not_modified(etag: str, max_age_s: int) -> Response:
    return Response(status_code=304, headers=cache_headers(etag, max_age_s))


def image_response(reply: Rendered, etag: str, max_age_s: int) -> Response:
    headers = cache_headers(etag, max_age_s)
    headers[RENDERER_HEADER] = reply.renderer.encode("ascii", "replace").decode()
    return Response(reply.body, media_type=reply.media_type, headers=headers)

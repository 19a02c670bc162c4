"""Image responses: bytes from a worker plus the caching and provenance headers.

:func:`render_image` is what both render routes end with: a 304 when ``If-None-Match``
names the ETag (no render at all), else the job on the pool and the image.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable

from fastapi import Response

from api_schemas.request import RenderRequest
from service.pool.pool import RenderPool
from service.pool.protocol import Job, Rendered
from service.version import package_version

RENDERER_HEADER = "X-Inkmesh-Renderer"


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
    headers.update(reply.headers)
    return Response(reply.body, media_type=reply.media_type, headers=headers)


async def render_image(pool: RenderPool, job: Job, *, if_none_match: str | None, max_age_s: int,
                       load: Callable[[], bytes] | None = None) -> Response:
    """``job`` (kind ``render``) rendered, or a 304 when ``if_none_match`` names its ETag.

    ``load`` supplies the mesh bytes when the worker lacks them (:meth:`RenderPool.run`).
    """
    assert job.request is not None
    etag = etag_of(job.mesh_id, job.request)
    if matches(if_none_match, etag):
        return not_modified(etag, max_age_s)
    reply = await pool.run(job, load=load)
    assert isinstance(reply, Rendered)
    return image_response(reply, etag, max_age_s)

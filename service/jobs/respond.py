"""``Prefer: respond-async`` (RFC 7240) on the render routes: 202 and a job, or the image."""

from __future__ import annotations

from collections.abc import Callable

from fastapi import Response
from fastapi.responses import JSONResponse

from service.http.responses import etag_of, matches, render_image
from service.jobs import JobRecord
from service.jobs.runner import JobRunner
from service.pool.pool import RenderPool
from service.pool.protocol import Job

RESPOND_ASYNC = "respond-async"


def wants_async(prefer: str | None) -> bool:
    """Whether a ``Prefer`` header asks for ``respond-async`` (among other preferences)."""
    if not prefer:
        return False
    return any(p.split(";", 1)[0].split("=", 1)[0].strip().lower() == RESPOND_ASYNC for p in prefer.split(","))


def accepted(record: JobRecord) -> Response:
    """202 with the job's status; ``Location`` is where to poll."""
    return JSONResponse(record.status().model_dump(mode="json"), status_code=202,
                        headers={"Location": f"/v1/jobs/{record.id}", "Preference-Applied": RESPOND_ASYNC})


async def render_or_accept(pool: RenderPool, jobs: JobRunner, job: Job, *, prefer: str | None,
                           if_none_match: str | None, max_age_s: int, instance: str,
                           load: Callable[[], bytes] | None = None, space: str | None = None) -> Response:
    """The image (:func:`render_image`), or with ``Prefer: respond-async`` a 202 and the job
    that renders it in the background; a 304 either way when ``If-None-Match`` names it."""
    assert job.request is not None
    if wants_async(prefer) and not matches(if_none_match, etag_of(job.mesh_id, job.request)):
        return accepted(await jobs.accept(job, load=load, instance=instance, space=space))
    return await render_image(pool, job, if_none_match=if_none_match, max_age_s=max_age_s, load=load)

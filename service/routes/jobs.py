"""/v1/jobs: render jobs started with ``Prefer: respond-async``; state, progress, result, cancel."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Response
from fastapi.concurrency import run_in_threadpool

from api_schemas.jobs import JobStatus
from service.deps import JobsDep, SpaceDep
from service.errors import JobNotDone, NotFound
from service.http import openapi
from service.jobs import JobRecord, JobStore

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])
JobId = Annotated[str, Path(pattern="^[0-9a-f]{32}$", description="The id in the 202's Location.")]


async def _record(store: JobStore, job_id: str, space: str | None) -> JobRecord:
    """The job ``job_id`` of the caller's key (another key's job is not found: not 403, so
    existence is not leaked)."""
    record = await run_in_threadpool(store.get, job_id)
    if record is None or record.space != space:
        raise NotFound(f"no job with id {job_id!r} (never started, or expired: jobs are kept "
                       "INKMESH_JOB_TTL_S after they were accepted)")
    return record


@router.get("/{job_id}", summary="A render job's state and progress", responses=openapi.errors(404, 422, 503))
async def get_job(job_id: JobId, jobs: JobsDep, space: SpaceDep) -> JobStatus:
    """`progress` counts the views (frames) rendered; when `state` is `done`, `result` is the
    URL of the image; when `failed`, `error` is the problem the synchronous call would have
    answered."""
    return (await _record(jobs.store, job_id, space)).status()


@router.get("/{job_id}/result", summary="A finished render job's image", response_class=Response,
            responses={200: {"description": "The rendered bytes, as the synchronous call answers them.",
                             "content": openapi.IMAGE_MEDIA_TYPES},
                       **openapi.errors(404, 409, 422, 503)})
async def get_job_result(job_id: JobId, jobs: JobsDep, space: SpaceDep) -> Response:
    record = await _record(jobs.store, job_id, space)
    if record.state != "done":
        raise JobNotDone(f"job {job_id} is {record.state} ({record.done} of {record.total} views done), "
                         "it has no result" + ("" if record.finished else "; poll GET /v1/jobs/" + job_id))
    body = await run_in_threadpool(jobs.store.result, job_id)
    if body is None:
        raise NotFound(f"the result of job {job_id} expired")
    return Response(body, media_type=record.media_type, headers=record.headers)


@router.delete("/{job_id}", summary="Cancel a render job", responses=openapi.errors(404, 422, 503))
async def cancel_job(job_id: JobId, jobs: JobsDep, space: SpaceDep) -> JobStatus:
    """A queued job is withdrawn, a running one stops after its current view; either is then
    `cancelled`. A finished job is left as it is."""
    return (await jobs.cancel(await _record(jobs.store, job_id, space))).status()

"""POST /v1/render: a mesh and params in one multipart request, the image back."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, Form, Request, Response, UploadFile

from service.deps import (
    AcceptHeader,
    FaultDep,
    IfNoneMatchHeader,
    JobsDep,
    PoolDep,
    PreferHeader,
    SettingsDep,
    SpaceDep,
)
from service.http import openapi
from service.http.params import finalize, parse_params
from service.http.upload import FORMAT_PART, MESH_PART, MODEL_PART, read_upload
from service.jobs.respond import render_or_accept
from service.pool.protocol import Job

router = APIRouter(tags=["render"])


@router.post("/v1/render", summary="Render an uploaded mesh", response_class=Response,
             responses=openapi.image(400, 406, 413, 415, 422, 500, 503, 504))
async def render(
    mesh: Annotated[UploadFile, File(description=MESH_PART)],
    http: Request,
    pool: PoolDep,
    jobs: JobsDep,
    settings: SettingsDep,
    fault: FaultDep,
    space: SpaceDep,
    params: Annotated[str | None, Form(description="RenderRequest as JSON (optional: defaults "
                                       "apply; a `preset` is merged under the other fields).")] = None,
    format: Annotated[str | None, Form(description=FORMAT_PART)] = None,
    model: Annotated[str | None, Form(description=MODEL_PART)] = None,
    accept: AcceptHeader = None,
    if_none_match: IfNoneMatchHeader = None,
    prefer: PreferHeader = None,
) -> Response:
    """Upload a mesh with its params and get the image (PNG or SVG: `output.format`, else
    the Accept header). For repeated renders of one mesh, upload it once with
    `POST /v1/meshes`. With `Prefer: respond-async`: 202 and a job to poll."""
    request = finalize(parse_params(params), accept=accept, settings=settings, loc=("params",))
    upload = await read_upload(mesh, format, settings, model)
    return await render_or_accept(pool, jobs, Job("render", upload.mesh_id, upload.fmt, upload.data, request, fault,
                                                  upload.model),
                                  prefer=prefer, if_none_match=if_none_match, max_age_s=settings.cache_max_age_s,
                                  instance=http.url.path, space=space)

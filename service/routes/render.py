"""POST /v1/render: a mesh and params in one multipart request, the image back."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, Form, Response, UploadFile

from service.deps import AcceptHeader, FaultDep, IfNoneMatchHeader, PoolDep, SettingsDep
from service.http import openapi
from service.http.params import finalize, parse_params
from service.http.responses import render_image
from service.http.upload import FORMAT_PART, MESH_PART, MODEL_PART, read_upload
from service.pool.protocol import Job

router = APIRouter(tags=["render"])


@router.post("/v1/render", summary="Render an uploaded mesh", response_class=Response,
             responses=openapi.image(400, 406, 413, 415, 422, 500, 503, 504))
async def render(
    mesh: Annotated[UploadFile, File(description=MESH_PART)],
    pool: PoolDep,
    settings: SettingsDep,
    fault: FaultDep,
    params: Annotated[str | None, Form(description="RenderRequest as JSON (optional: defaults "
                                       "apply; a `preset` is merged under the other fields).")] = None,
    format: Annotated[str | None, Form(description=FORMAT_PART)] = None,
    model: Annotated[str | None, Form(description=MODEL_PART)] = None,
    accept: AcceptHeader = None,
    if_none_match: IfNoneMatchHeader = None,
) -> Response:
    """Upload a mesh with its params and get the image (PNG or SVG: `output.format`, else
    the Accept header). For repeated renders of one mesh, upload it once with
    `POST /v1/meshes`."""
    request = finalize(parse_params(params), accept=accept, settings=settings, loc=("params",))
    upload = await read_upload(mesh, format, settings, model)
    return await render_image(pool, Job("render", upload.mesh_id, upload.fmt, upload.data, request, fault, upload.model),
                              if_none_match=if_none_match, max_age_s=settings.cache_max_age_s)

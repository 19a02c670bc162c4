"""POST /v1/render: a mesh and params in one multipart request, the image back."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, Form, Header, Response, UploadFile

from service import openapi
from service.deps import FaultDep, PoolDep, SettingsDep
from service.params import finalize, parse_params
from service.protocol import Job, Rendered
from service.responses import etag_of, image_response, matches, not_modified
from service.routes.upload import FORMAT_PART, MESH_PART, read_upload

router = APIRouter(tags=["render"])


@router.post(
    "/v1/render",
    response_class=Response,
    summary="Render an uploaded mesh",
    responses={**openapi.image("The rendered image."),
               **openapi.errors(400, 406, 413, 415, 422, 500, 503, 504)},
)
async def render(
    mesh: Annotated[UploadFile, File(description=MESH_PART)],
    pool: PoolDep,
    settings: SettingsDep,
    fault: FaultDep,
    params: Annotated[str | None, Form(description="RenderRequest as JSON (optional: defaults "
                                       "apply; a `preset` is merged under the other fields).")] = None,
    format: Annotated[str | None, Form(description=FORMAT_PART)] = None,
    accept: Annotated[str | None, Header(include_in_schema=False)] = None,
    if_none_match: Annotated[str | None, Header(include_in_schema=False)] = None,
) -> Response:
    """Upload a mesh with its params and get the image (PNG or SVG: `output.format`, else
    the Accept header). For repeated renders of one mesh, upload it once with
    `POST /v1/meshes`."""
    request = finalize(parse_params(params), accept=accept, settings=settings, loc=("params",))
    upload = await read_upload(mesh, format, settings)
    etag = etag_of(upload.mesh_id, request)
    if matches(if_none_match, etag):
        return not_modified(etag, settings.cache_max_age_s)
    reply = await pool.run(Job("render", upload.mesh_id, upload.fmt, upload.data, request, fault))
    assert isinstance(reply, Rendered)
    return image_response(reply, etag, settings.cache_max_age_s)

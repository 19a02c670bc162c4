"""/v1/meshes: upload once (id = content hash), then render by id with JSON params."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, File, Form, Path, Request, Response, UploadFile
from fastapi.concurrency import run_in_threadpool

from api_schemas.meshes import MeshInfo
from api_schemas.request import RenderRequest
from service.deps import (
    AcceptHeader,
    FaultDep,
    IfNoneMatchHeader,
    JobsDep,
    MetricsDep,
    PoolDep,
    PreferHeader,
    SettingsDep,
    SpaceDep,
    StoreDep,
)
from service.errors import NotFound
from service.http import openapi
from service.http.json_route import JsonGuardedRoute
from service.http.params import finalize
from service.http.upload import FORMAT_PART, MESH_PART, MODEL_PART, stage_upload
from service.jobs.respond import render_or_accept
from service.logs import bind
from service.pool.protocol import Job, Stats
from service.store import MeshStore
from service.store.disk import DiskMeshStore

router = APIRouter(prefix="/v1/meshes", tags=["meshes"], route_class=JsonGuardedRoute)
MeshId = Annotated[str, Path(pattern="^[0-9a-f]{64}$", description="The id POST /v1/meshes returned.")]


async def _info(store: MeshStore, mesh_id: str, space: str | None) -> MeshInfo:
    bind(mesh_id=mesh_id)
    # A shared (Redis) store is a network round trip, seconds during an outage: in a thread.
    # The disk store answers from memory, sooner than a thread hop (two wake-ups) would.
    # Another API key's mesh is not in this space: the same 404, nothing says it exists.
    if isinstance(store, DiskMeshStore):
        info = store.get(mesh_id, space=space)
    else:
        info = await run_in_threadpool(lambda: store.get(mesh_id, space=space))
    if info is None:
        raise NotFound(f"no mesh with id {mesh_id!r} in the store (never uploaded, deleted, or "
                       "evicted when the store was full); upload it with POST /v1/meshes")
    return info


@router.post(
    "",
    status_code=201,
    summary="Upload a mesh",
    responses={200: {"model": MeshInfo, "description": "These bytes were uploaded before: the stored entry."},
               **openapi.errors(400, 413, 415, 500, 503, 504)},
)
async def upload_mesh(
    mesh: Annotated[UploadFile, File(description=MESH_PART)],
    response: Response,
    pool: PoolDep,
    store: StoreDep,
    settings: SettingsDep,
    metrics: MetricsDep,
    fault: FaultDep,
    space: SpaceDep,
    format: Annotated[str | None, Form(description=FORMAT_PART)] = None,
    model: Annotated[str | None, Form(description=MODEL_PART)] = None,
) -> MeshInfo:
    """Parse and store a mesh; its id is the sha256 of its format and bytes, so the same
    file always gets the same id, and a second upload is not parsed again."""
    staged = await run_in_threadpool(lambda: store.stage(space=space))
    try:
        upload = await stage_upload(mesh, format, settings, staged, model)
        response.headers["Location"] = f"/v1/meshes/{upload.mesh_id}"
        known = await run_in_threadpool(lambda: store.get(upload.mesh_id, space=space))
        if known is not None:
            metrics.store_meshes_uploaded.labels("existing").inc()
            response.status_code = 200
            return known
        # the worker parses the staged file and writes the prepared entry into the store
        reply = await pool.run(Job("stats", upload.mesh_id, upload.fmt, None, None, fault, upload.model,
                                   space=space, stored=True, path=str(upload.path)))
        assert isinstance(reply, Stats)
        info = MeshInfo(id=upload.mesh_id, format=upload.fmt, model=upload.model, bytes=upload.size,
                        **reply.stats.model_dump())
        await run_in_threadpool(lambda: store.put_file(info, upload.path, space=space))
    finally:
        staged.unlink(missing_ok=True)
    metrics.store_meshes_uploaded.labels("new").inc()
    metrics.store_bytes.set(store.total_bytes)
    return info


@router.get("/{mesh_id}", summary="A stored mesh's stats", responses=openapi.errors(404, 422))
async def get_mesh(mesh_id: MeshId, store: StoreDep, space: SpaceDep) -> MeshInfo:
    return await _info(store, mesh_id, space)


@router.delete("/{mesh_id}", status_code=204, response_class=Response, summary="Delete a stored mesh",
               responses=openapi.errors(404, 422))
async def delete_mesh(mesh_id: MeshId, store: StoreDep, metrics: MetricsDep, space: SpaceDep) -> Response:
    bind(mesh_id=mesh_id)
    if not await run_in_threadpool(lambda: store.delete(mesh_id, space=space)):
        raise NotFound(f"no mesh with id {mesh_id!r} in the store")
    metrics.store_bytes.set(store.total_bytes)
    return Response(status_code=204)


@router.post("/{mesh_id}/render", summary="Render a stored mesh", response_class=Response,
             responses=openapi.image(400, 404, 406, 413, 422, 500, 503, 504))
async def render_mesh(
    mesh_id: MeshId,
    http: Request,
    pool: PoolDep,
    jobs: JobsDep,
    store: StoreDep,
    settings: SettingsDep,
    fault: FaultDep,
    space: SpaceDep,
    params: Annotated[RenderRequest | None, Body(openapi_examples=openapi.preset_examples())] = None,
    accept: AcceptHeader = None,
    if_none_match: IfNoneMatchHeader = None,
    prefer: PreferHeader = None,
) -> Response:
    """Render a mesh uploaded with POST /v1/meshes; the body is a RenderRequest (JSON),
    absent for all defaults. The worker that already holds the mesh is preferred. With
    `Prefer: respond-async`: 202 and a job to poll."""
    info = await _info(store, mesh_id, space)
    request = finalize(params or RenderRequest.model_validate({}), accept=accept, settings=settings, loc=("body",))
    return await render_or_accept(pool, jobs, Job("render", mesh_id, info.format, None, request, fault, info.model,
                                                           space=space, stored=True),
                                  prefer=prefer, if_none_match=if_none_match, max_age_s=settings.cache_max_age_s,
                                  instance=http.url.path, space=space,
                                  # with prepared meshes shared, a worker that must parse reads the file itself
                                  load=None if settings.store_prepared else lambda: store.read(mesh_id, space=space))

"""Liveness, readiness and Prometheus metrics."""

from __future__ import annotations

from fastapi import APIRouter, Response
from fastapi.responses import JSONResponse

from api_schemas.health import Health, Readiness
from service.deps import MetricsDep, PoolDep, StoreDep
from service.metrics import CONTENT_TYPE

router = APIRouter(tags=["health"])


@router.get("/healthz", summary="The process is up")
async def healthz() -> Health:
    return Health()


@router.get("/readyz", summary="All workers are started and warm", response_model=Readiness,
            responses={503: {"model": Readiness, "description": "Some worker is starting, restarting or failing to start."}})
async def readyz(pool: PoolDep) -> JSONResponse:
    status = pool.status()
    return JSONResponse(status.model_dump(mode="json"), status_code=200 if pool.ready else 503)


@router.get("/metrics", summary="Prometheus metrics", response_class=Response,
            responses={200: {"content": {"text/plain": {"schema": {"type": "string"}}}, "description": "Prometheus text format."}})
async def metrics(metrics: MetricsDep, store: StoreDep) -> Response:
    metrics.store_bytes.set(store.total_bytes)
    return Response(metrics.render(), media_type=CONTENT_TYPE)

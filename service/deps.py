"""FastAPI dependencies, as ``Annotated`` aliases the routes put in their signatures.

Everything comes from ``app.state``, filled by ``create_app`` and its lifespan.
"""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Request

from service.metrics import Metrics
from service.pool import RenderPool
from service.settings import Settings
from service.store import MeshStore

FAULT_HEADER = "X-Inkmesh-Fault"


def get_settings(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


def get_pool(request: Request) -> RenderPool:
    pool: RenderPool = request.app.state.pool
    return pool


def get_store(request: Request) -> MeshStore:
    store: MeshStore = request.app.state.store
    return store


def get_metrics(request: Request) -> Metrics:
    metrics: Metrics = request.app.state.metrics
    return metrics


def get_fault(request: Request) -> str | None:
    """The test-only fault header, honoured only with ``INKMESH_FAULT_INJECTION=true``."""
    if not get_settings(request).fault_injection:
        return None
    return request.headers.get(FAULT_HEADER)


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[RenderPool, Depends(get_pool)]
StoreDep = Annotated[MeshStore, Depends(get_store)]
MetricsDep = Annotated[Metrics, Depends(get_metrics)]
FaultDep = Annotated[str | None, Depends(get_fault)]

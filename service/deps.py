"""FastAPI dependencies, as ``Annotated`` aliases the routes put in their signatures.

Everything comes from ``app.state``, filled by ``create_app`` and its lifespan. Each getter
is ``async`` although it never awaits: FastAPI runs a plain ``def`` dependency in its thread
pool, a thread hop (two wake-ups) per dependency per request. The headers the render routes
read are aliases here too, left out of the OpenAPI document (content negotiation and
conditional requests are HTTP's, not the API's).
"""

from __future__ import annotations

from typing import Annotated, cast

from fastapi import Depends, Header, Request

from service.jobs.runner import JobRunner
from service.keys import ApiKey
from service.metrics import Metrics
from service.pool.pool import RenderPool
from service.settings import Settings
from service.store import MeshStore

FAULT_HEADER = "X-Inkmesh-Fault"


async def get_settings(request: Request) -> Settings:
    return cast(Settings, request.app.state.settings)


async def get_pool(request: Request) -> RenderPool:
    return cast(RenderPool, request.app.state.pool)


async def get_store(request: Request) -> MeshStore:
    return cast(MeshStore, request.app.state.store)


async def get_jobs(request: Request) -> JobRunner:
    return cast(JobRunner, request.app.state.jobs)


async def get_metrics(request: Request) -> Metrics:
    return cast(Metrics, request.app.state.metrics)


async def get_space(request: Request) -> str | None:
    """The caller's mesh space: its API key's name, or None (keys off: one shared space)."""
    key = getattr(request.state, "api_key", None)
    return key.name if isinstance(key, ApiKey) else None


async def get_key(request: Request) -> ApiKey | None:
    """The caller's API key (set by the ApiKeys middleware), None with keys off."""
    key = getattr(request.state, "api_key", None)
    return key if isinstance(key, ApiKey) else None


async def get_fault(request: Request) -> str | None:
    """The test-only fault header, honoured only with ``INKMESH_FAULT_INJECTION=true``."""
    if not cast(Settings, request.app.state.settings).fault_injection:
        return None
    return request.headers.get(FAULT_HEADER)


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[RenderPool, Depends(get_pool)]
StoreDep = Annotated[MeshStore, Depends(get_store)]
MetricsDep = Annotated[Metrics, Depends(get_metrics)]
JobsDep = Annotated[JobRunner, Depends(get_jobs)]
PreferHeader = Annotated[str | None, Header(description="`respond-async` (RFC 7240): answer 202 at once "
                                             "with a job (`Location: /v1/jobs/{id}`) instead of the image.")]
FaultDep = Annotated[str | None, Depends(get_fault)]
SpaceDep = Annotated[str | None, Depends(get_space)]
KeyDep = Annotated[ApiKey | None, Depends(get_key)]
AcceptHeader = Annotated[str | None, Header(include_in_schema=False)]
IfNoneMatchHeader = Annotated[str | None, Header(include_in_schema=False)]

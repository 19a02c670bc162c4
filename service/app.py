"""``create_app(settings)``: the FastAPI app; its lifespan starts and stops the pool."""

from __future__ import annotations

import asyncio
import logging
import signal
from collections.abc import AsyncIterator, Callable
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware

from service.http import openapi, problems, webui
from service.http.middleware.api_keys import ApiKeys
from service.http.middleware.body_limit import BodyLimit
from service.http.middleware.rate_limit import RateLimits
from service.http.middleware.request_id import RequestId
from service.http.middleware.request_metrics import RequestMetrics
from service.jobs import open_job_store
from service.jobs.runner import JobRunner
from service.keys import KeyRing
from service.metrics import Metrics
from service.pool.pool import RenderPool
from service.ratelimit.limiter import Limiter
from service.routes import health, jobs, meshes, presets, render, samples
from service.settings import Settings
from service.store import open_store
from service.version import package_version

log = logging.getLogger("inkmesh.service")

DESCRIPTION = """Non-photorealistic rendering of 3D meshes: toon shading, silhouettes, creases,
hidden lines, halos, wireframes. Errors are RFC 9457 `application/problem+json`."""


def create_app(settings: Settings) -> FastAPI:
    """The app for ``settings``; reads INKMESH_API_KEYS_FILE when set (raises
    :class:`~service.keys.KeysFileError` saying what is wrong with it)."""
    metrics = Metrics()
    keys = KeyRing(settings.api_keys_file) if settings.api_keys_file is not None else None
    # a render slot lapses by itself past the longest a render may take (queue wait + run)
    limiter = Limiter(None if settings.mesh_store == "disk" else settings.mesh_store,
                      lease_s=2 * settings.render_timeout_s + 5)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        reload_on_sighup = keys is not None and _on_signal(signal.SIGHUP, keys.reload)
        limiter.start()
        app.state.store = open_store(settings)
        metrics.store_bytes.set(app.state.store.total_bytes)
        pool = RenderPool(settings, metrics)
        app.state.pool = pool
        await pool.start()
        app.state.jobs = JobRunner(open_job_store(settings), pool, settings)
        log.info("inkmesh: %d workers starting; mesh store %s", settings.workers,
                 settings.store_dir if settings.mesh_store == "disk" else "Redis")
        try:
            yield
        finally:
            await app.state.jobs.close()
            if reload_on_sighup:
                asyncio.get_running_loop().remove_signal_handler(signal.SIGHUP)
            await pool.close(settings.shutdown_grace_s)
            app.state.jobs.store.close()
            app.state.store.close()
            await limiter.close()
            log.info("inkmesh: workers stopped")

    app = FastAPI(title="inkmesh", version=package_version(), description=DESCRIPTION, lifespan=lifespan,
                  separate_input_output_schemas=False, generate_unique_id_function=openapi.operation_id)
    app.state.settings = settings
    app.state.metrics = metrics
    app.state.keys = keys
    for module in (render, meshes, jobs, presets, health, samples):
        app.include_router(module.router)
    webui.install(app, settings.web_dir)
    problems.install(app)
    openapi.install(app)
    app.add_middleware(BodyLimit, max_bytes=settings.max_upload_bytes)
    app.add_middleware(RateLimits, limiter=limiter, settings=settings, metrics=metrics)  # after the key check
    if keys is not None:  # outside the body limit: no 413 tells a caller without a key anything
        app.add_middleware(ApiKeys, keys=keys, metrics_auth=settings.metrics_auth, metrics=metrics)
    if settings.cors_origins:
        exposed = ["ETag", "X-Inkmesh-Renderer", "Retry-After", "X-Request-ID", "RateLimit", "RateLimit-Policy",
                   "X-Inkmesh-Sprite", "Location"]
        app.add_middleware(CORSMiddleware, allow_origins=settings.cors_origins, allow_methods=["*"],
                           allow_headers=["*"], expose_headers=exposed)
    app.add_middleware(RequestMetrics, metrics=metrics)
    app.add_middleware(RequestId)  # outermost: every answer, even a bug's 500, has the id
    return app


def _on_signal(signum: int, callback: Callable[[], object]) -> bool:
    """Run ``callback`` on the loop at ``signum``; False where the loop cannot (not the main
    thread, as under the test suite's in-thread servers)."""
    try:
        asyncio.get_running_loop().add_signal_handler(signum, callback)
    except (RuntimeError, ValueError, NotImplementedError):
        log.info("inkmesh: not in the main thread, so signal %d is not handled", signum)
        return False
    return True

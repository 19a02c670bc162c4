"""``create_app(settings)``: the FastAPI app; its lifespan starts and stops the pool."""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware

from service.http import openapi, problems, webui
from service.http.middleware.body_limit import BodyLimit
from service.http.middleware.request_metrics import RequestMetrics
from service.jobs import open_job_store
from service.jobs.runner import JobRunner
from service.metrics import Metrics
from service.pool.pool import RenderPool
from service.routes import health, jobs, meshes, presets, render, samples
from service.settings import Settings
from service.store import open_store
from service.version import package_version

log = logging.getLogger("inkmesh.service")

DESCRIPTION = """Non-photorealistic rendering of 3D meshes: toon shading, silhouettes, creases,
hidden lines, halos, wireframes. Errors are RFC 9457 `application/problem+json`."""


def create_app(settings: Settings) -> FastAPI:
    metrics = Metrics()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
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
            await pool.close(settings.shutdown_grace_s)
            app.state.jobs.store.close()
            app.state.store.close()
            log.info("inkmesh: workers stopped")

    app = FastAPI(title="inkmesh", version=package_version(), description=DESCRIPTION, lifespan=lifespan,
                  separate_input_output_schemas=False, generate_unique_id_function=openapi.operation_id)
    app.state.settings = settings
    app.state.metrics = metrics
    for module in (render, meshes, jobs, presets, health, samples):
        app.include_router(module.router)
    webui.install(app, settings.web_dir)
    problems.install(app)
    openapi.install(app)
    app.add_middleware(BodyLimit, max_bytes=settings.max_upload_bytes)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=settings.cors_origins, allow_methods=["*"],
                           allow_headers=["*"], expose_headers=["ETag", "X-Inkmesh-Renderer", "Retry-After",
                                                                      "X-Inkmesh-Sprite", "Location"])
    app.add_middleware(RequestMetrics, metrics=metrics)
    return app

"""Settings: every knob of the service, read from ``INKMESH_*`` environment variables.

``Settings()`` reads the environment; tests build ``Settings(workers=1, ...)`` explicitly.
Nothing else in inkmesh reads ``os.environ``.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from service.logs import LogFormat

LogLevel = Literal["critical", "error", "warning", "info", "debug"]
Positive = Annotated[float, Field(gt=0)]


def _cpu_count() -> int:
    return os.cpu_count() or 1


def auto_llvmpipe_threads(cpus: int, workers: int) -> int:
    """Rasterizer threads per worker when ``INKMESH_LLVMPIPE_THREADS`` is unset.

    ``ceil(cpus / workers)``, so that busy workers together run about one rasterizer thread
    per CPU instead of Mesa's default of one per CPU *each* (16 workers on 16 CPUs: 16
    threads, not 256); but at least 2 where there are 2 CPUs, because a lone request on an
    idle box rasterizes on all of its worker's threads (on 2 CPUs, one thread makes a
    1024² toon frame of the bunny about 1.6x slower), and at most ``cpus``.
    """
    cpus, workers = max(1, cpus), max(1, workers)
    return max(min(2, cpus), min(cpus, -(-cpus // workers)))


def _store_dir() -> Path:
    return Path(tempfile.gettempdir()) / "inkmesh-meshes"


class Settings(BaseSettings):
    """The service's configuration; field ``x`` is the variable ``INKMESH_X``."""

    model_config = SettingsConfigDict(env_prefix="INKMESH_", extra="forbid", frozen=True)

    host: str = Field(default="127.0.0.1", description="Address `inkmesh serve` binds.")
    port: int = Field(default=8000, ge=0, le=65535, description="Port `inkmesh serve` binds (0: any free port).")
    workers: int = Field(default_factory=_cpu_count, ge=1, le=256,
                         description="Render worker processes (default: the CPU count).")
    queue_depth: int = Field(default=64, ge=0, description="Requests that may wait for a free worker; "
                             "one more is answered 503 with Retry-After.")
    retry_after_s: int = Field(default=1, ge=1, description="Retry-After seconds on a 503.")
    render_timeout_s: Positive = Field(default=30.0, description="Deadline for one job in a worker "
                                       "(parse or render); past it the worker is killed and "
                                       "the request gets 504. Also the longest wait in the queue.")
    max_upload_bytes: int = Field(default=64 * 2**20, ge=1, description="Largest request body (mesh "
                                  "upload plus params), bytes; larger is refused with 413.")
    max_request_pixels: int = Field(default=64 * 2**20, ge=1, description="Most output pixels one "
                                    "request may render: width × height × views (frames); more is "
                                    "refused with 413.")
    frame_timeout_s: Positive = Field(default=5.0, description="Deadline added per view after the "
                                      "first: a request of n views has render_timeout_s + (n - 1) × "
                                      "frame_timeout_s in its worker (and as its longest queue wait).")
    job_ttl_s: int = Field(default=3600, ge=1, description="An async job (`Prefer: respond-async`) and "
                           "its result are kept this long after it was accepted, seconds; kept in "
                           "the mesh store's backend (the disk directory, or Redis).")
    max_faces: int = Field(default=2_000_000, ge=1, description="Most triangles a mesh may have (413).")
    stencil_max_faces: int = Field(
        default=50_000, ge=1,
        description="Most triangles for the per-polygon `stencil` wireframe (413 beyond, naming the faster methods).",
    )
    max_width: int = Field(default=4096, ge=1, le=4096, description="Widest output image, pixels (422).")
    max_height: int = Field(default=4096, ge=1, le=4096, description="Tallest output image, pixels (422).")
    max_svg_bytes: int = Field(default=64 * 2**20, ge=1, description="Largest SVG a render may write, "
                               "bytes, as estimated from its paths and points before writing; "
                               "larger is refused with 413.")
    mesh_store: str = Field(default="disk", pattern=r"^(disk|(rediss?|unix)://.+)$",
                            description="Where uploaded meshes live: `disk` (a local directory, "
                            "INKMESH_STORE_DIR), or a Redis URL shared by every replica "
                            "(`redis://host:6379/0`, `rediss://` for TLS).")
    mesh_store_ttl_s: int = Field(default=7 * 86400, ge=0, description="Redis store only: an entry "
                                  "expires this long after its last upload or use, seconds; 0: "
                                  "never (Redis maxmemory with an LRU policy bounds it).")
    store_dir: Path = Field(default_factory=_store_dir,
                            description="Directory of the uploaded-mesh store.")
    store_prepared: bool = Field(default=True, description="Share prepared meshes (parsed arrays and "
                                 "features) through the mesh store: written once at upload, read by "
                                 "any worker that does not hold the mesh instead of parsing it again. "
                                 "Counts in the store's size (about 150 bytes per triangle).")
    store_max_bytes: int = Field(default=2 * 2**30, ge=1, description="Mesh-store size cap, bytes; the "
                                 "least recently used meshes are evicted past it.")
    poison_ttl_s: int = Field(default=600, ge=0, description="A job (mesh id and params) that crashed two "
                              "workers in a row is refused with 500 at once for this long, seconds, "
                              "instead of run again; 0: never quarantined (each crash is retried once).")
    store_key_max_bytes: int | None = Field(default=None, ge=1, description="With API keys: most bytes "
                                            "one key's meshes may hold (disk or Redis), its least "
                                            "recently used evicted past it; unset: only the global cap.")
    api_keys_file: Path | None = Field(default=None, description="JSON file of API keys "
                                       '(`{"name": {"sha256": "<hex>", "rate_per_s": 5, "burst": 20, '
                                       '"max_concurrent": 4}}`, hashes only); set: every /v1 route '
                                       "needs `Authorization: Bearer <key>` or `X-API-Key`, each key "
                                       "its own mesh space. Re-read on SIGHUP. Unset: no auth.")
    rate_per_s: Positive | None = Field(default=None, description="Requests per second, sustained, each API "
                                        "key may make to /v1 (a key's own `rate_per_s` wins); with keys "
                                        "off, each client address. Unset: no request budget.")
    rate_burst: int | None = Field(default=None, ge=1, description="Requests at once above the sustained "
                                   "rate (a key's own `burst` wins); unset: the rate rounded up.")
    max_concurrent: int | None = Field(default=None, ge=1, description="Renders and uploads in flight at "
                                       "once per API key (a key's own `max_concurrent` wins) or, with "
                                       "keys off, per client address. Unset: no cap.")
    metrics_auth: bool = Field(default=False, description="With API keys: /metrics needs a key too.")
    worker_cache_size: int = Field(default=16, ge=1, description="Prepared meshes (features and GPU "
                                   "buffers) each worker keeps, least recently used dropped.")
    worker_memory_mb: int = Field(default=4096, ge=0, description="Data-segment limit per worker "
                                  "(RLIMIT_DATA), MiB; a parse needing more is refused "
                                  "with 413. 0: no limit.")
    egl_device: int | None = Field(default=None, ge=0, description="EGL device index every worker's "
                                   "context is pinned to (multi-GPU hosts); unset: the default.")
    llvmpipe_threads: int | None = Field(default=None, ge=1, le=64, description="Rasterizer threads per "
                                         "worker when the GL driver is Mesa's llvmpipe (sets "
                                         "LP_NUM_THREADS in the worker); unset: ceil(CPUs / workers), "
                                         "at least 2 (on 2 CPUs or more), at most the CPU count.")
    png_level: int = Field(default=1, ge=0, le=9, description="zlib level of PNG output (speed over size).")
    cors_origins: list[str] = Field(default_factory=list, description="Origins allowed by CORS, "
                                    'as JSON (`["https://app.example"]`); `["*"]` for any; '
                                    "empty: CORS off.")
    cache_max_age_s: int = Field(default=86400, ge=0, description="Cache-Control max-age of rendered "
                                 "images, seconds.")
    shutdown_grace_s: Positive = Field(default=10.0, description="On SIGTERM/SIGINT, how long in-flight "
                                       "renders may finish before workers are killed.")
    web_dir: Path | None = Field(default_factory=lambda: Path(__file__).resolve().parents[1] / "web" / "dist",
                                 description="The built web front end served at `/` (unset or "
                                 "without index.html: no front end).")
    samples_dir: Path | None = Field(default=None, description="Directory of sample meshes the web "
                                     "front end offers (GET /samples); unset: none.")
    log_level: LogLevel = Field(default="info", description="Log level of the service and uvicorn.")
    log_format: LogFormat = Field(default="text", description="`text`, or `json`: one JSON object per "
                                  "line (time, level, logger, message, request_id, route, status, "
                                  "duration_ms, worker, mesh_id, key name).")
    fault_injection: bool = Field(default=False, description="Test only: honour the "
                                  "`X-Inkmesh-Fault` request header (crash, hang, sleep:S). "
                                  "Never enable in production.")

    @property
    def worker_llvmpipe_threads(self) -> int:
        """LP_NUM_THREADS each worker gets: ``llvmpipe_threads``, else
        :func:`auto_llvmpipe_threads` of this machine's CPUs and ``workers``."""
        if self.llvmpipe_threads is not None:
            return self.llvmpipe_threads
        return auto_llvmpipe_threads(_cpu_count(), self.workers)

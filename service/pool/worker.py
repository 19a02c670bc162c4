"""What runs inside one worker process: its own EGL context, a mesh cache, a job loop.

:func:`main` is the ``spawn`` target :mod:`service.pool.process` starts, so no GL state or
thread is inherited. The mesh cache is the Renderer's own (``cached``, ``load``, ``held``),
keyed by content hash, which is the service's mesh id. Untrusted mesh bytes are parsed only
here, under the pool's deadline and this process's memory limit.

A mesh the cache lacks comes, in this order, from the store's prepared entry (a stored mesh
when ``config.shared`` is set: :mod:`service.store.prepared`), else from parsing the bytes
the job carries. A stored mesh parsed here gets its prepared entry written: at upload before
the reply, after a render once the reply is sent (:meth:`Worker.after_reply`).
"""

from __future__ import annotations

import logging
import os
import resource
import signal
import time
from collections.abc import Callable
from multiprocessing.connection import Connection
from pathlib import Path

from api_schemas.lines import Crease
from api_schemas.meshes import MeshStats
from renderer.assets import asset_summary
from renderer.engine import Renderer
from renderer.errors import InkmeshError, LimitExceeded, RenderError
from renderer.features import crease_edges
from renderer.prepared import PreparedMesh
from renderer.vector import threads
from renderer.vector.svg import Drawing
from renderer.views import ViewsResult
from service import logs
from service.pool.protocol import (
    Cancel,
    Failed,
    Job,
    Progress,
    Ready,
    Rendered,
    Reply,
    StartFailed,
    Stats,
    WorkerConfig,
)
from service.pool.reply_buffer import ReplyBuffer
from service.pool.svg_size import estimate_svg_bytes
from service.pool.warmup import warm_up
from service.store.prepared import SharedMeshes
from service.timeline import stamp

log = logging.getLogger("inkmesh.worker")
DEFAULT_CREASE_DEG = Crease().angle  # the angle MeshStats.crease_edges counts at


def main(conn: Connection, config: WorkerConfig, reply_buffer: ReplyBuffer | None = None) -> None:
    """Process entry point: start, announce, then answer jobs until ``None`` or EOF; a
    rendered body goes through ``reply_buffer`` when there is one."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the API process decides when we stop
    logs.configure(config.log_level, "json" if config.log_format == "json" else "text", worker=config.index)
    try:
        worker = Worker(config)
    except Exception as exc:  # report why, so /readyz and the log can say it
        conn.send(StartFailed(f"{type(exc).__name__}: {exc}"))
        return
    conn.send(Ready(worker.renderer.info.renderer, worker.renderer.info.version))
    while True:
        try:
            job = conn.recv()
            stamp("worker.recv")
        except (EOFError, OSError):
            break
        if job is None:
            break
        if isinstance(job, Cancel):  # came after its job had finished
            continue
        reply = worker.handle(job, progress=_reporter(conn, worker))
        stamp("worker.handled")
        if reply_buffer is not None:
            reply_buffer.trim()  # the pool read the last reply before it sent this job
            reply = reply_buffer.pack(reply)
            if job.fault == "reply_crash" and config.fault_injection:
                inject("crash")  # test-only: the body is in the buffer, its message never sent
        stamp("worker.packed")
        conn.send(reply)
        stamp("worker.sent")
        worker.after_reply()
        if worker.stopping:
            break
    worker.close()


class Cancelled(InkmeshError):
    """The job was cancelled between two of its views (its request went away)."""


def _reporter(conn: Connection, worker: Worker) -> Callable[[int, int], None]:
    """A progress callback: each view done is reported; a Cancel (or the pool's stop, None)
    that arrived meanwhile stops the job before the next view."""

    def report(done: int, total: int) -> None:
        conn.send(Progress(done, total))
        if conn.poll():
            message = conn.recv()
            if message is None:
                worker.stopping = True
            if message is None or isinstance(message, Cancel):
                raise Cancelled(f"cancelled after {done} of {total} views")

    return report


class Worker:
    def __init__(self, config: WorkerConfig) -> None:
        self.config = config
        if config.memory_mb:
            limit = config.memory_mb * 2**20
            resource.setrlimit(resource.RLIMIT_DATA, (limit, limit))
        if config.llvmpipe_threads:  # read by Mesa when the context is made, so set it first
            os.environ["LP_NUM_THREADS"] = str(config.llvmpipe_threads)
            threads.limit(config.llvmpipe_threads)  # the SVG's array work: the same share of the CPUs
        self.stopping = False
        self.renderer = Renderer(cache_size=config.cache_size, device_index=config.egl_device,
                                 max_faces=config.max_faces, max_bytes=config.max_bytes,
                                 stencil_max_faces=config.stencil_max_faces)
        warm_up(self.renderer)
        self.shared = SharedMeshes(config.shared) if config.shared is not None else None
        self._unsaved: tuple[PreparedMesh, str | None] | None = None  # parsed by a render, for after_reply

    def handle(self, job: Job, *, progress: Callable[[int, int], None] | None = None) -> Reply:
        """The reply to ``job``, its log lines bound to the job's request id and mesh;
        ``progress(done, total)`` after each view of a multi-view request (it may raise
        :class:`Cancelled`)."""
        token = logs.current.set(logs.RequestContext(job.request_id or "-", mesh_id=job.mesh_id))
        started = time.perf_counter()
        try:
            reply = self._handle(job, progress)
        finally:
            logs.current.reset(token)
        outcome = f"failed: {reply.error}" if isinstance(reply, Failed) else "done"
        log.info("%s job %s in %.1f ms", job.kind, outcome, (time.perf_counter() - started) * 1000,
                 extra={"request_id": job.request_id, "mesh_id": job.mesh_id})
        return reply

    def _handle(self, job: Job, progress: Callable[[int, int], None] | None) -> Reply:
        try:
            if job.fault and self.config.fault_injection:
                inject(job.fault)
            prepared = self.renderer.cached(job.mesh_id)
            parsed = prepared is None
            if prepared is None:
                prepared = self._load(job)
            if job.kind == "stats":
                return Stats(mesh_stats(prepared), parsed, self.renderer.held())
            assert job.request is not None
            stamp("worker.render")
            result = self.renderer.run(prepared, job.request, progress=self._frames(job, progress))
            stamp("worker.rendered")
            renders = result.renders if isinstance(result, ViewsResult) else [result]
            self._check_svg([r.drawing for r in renders if r.drawing is not None])
            body, media_type = result.encode(level=self.config.png_level)
            stamp("worker.encoded")
            return Rendered(body, media_type, self.renderer.info.renderer, parsed, self.renderer.held(),
                            result.headers)
        except InkmeshError as exc:
            return Failed(type(exc).__name__, str(exc), self.renderer.held())
        except MemoryError:
            return Failed("LimitExceeded", "the mesh needs more memory than a worker may use "
                          f"({self.config.memory_mb:,} MiB); send a smaller mesh", self.renderer.held())
        except Exception as exc:  # a bug: log it here, tell the client only that it failed
            log.exception("worker %d: unexpected error", self.config.index)
            return Failed("RenderError", f"the renderer failed unexpectedly ({type(exc).__name__}); "
                          "the error is logged on the server", self.renderer.held())

    def _check_svg(self, drawings: list[Drawing]) -> None:
        """Refuse (413) an SVG (a sheet: its views' drawings together) whose size bound passes
        ``max_svg_bytes``, before writing it."""
        if not drawings:
            return
        sizes = [estimate_svg_bytes(d) for d in drawings]
        total, paths, points = (sum(getattr(z, k) for z in sizes) for k in ("bytes", "paths", "points"))
        if total > self.config.max_svg_bytes:
            raise LimitExceeded(
                f"the SVG would be up to {total:,} bytes ({paths:,} paths, {points:,} points), "
                f"over this server's INKMESH_MAX_SVG_BYTES ({self.config.max_svg_bytes:,}): draw fewer line "
                "types (turn off lines.wireframe or lines.boundary), a narrower crease range (raise "
                "lines.crease.angle), a smaller output.width/height, a simpler mesh, or ask for "
                "output.format png")

    def _frames(self, job: Job, progress: Callable[[int, int], None] | None) -> Callable[[int, int], None] | None:
        """``progress``, after the test-only ``frame_sleep:S`` fault's sleep per view."""
        if not (job.fault and job.fault.startswith("frame_sleep:") and self.config.fault_injection):
            return progress
        pause = float(job.fault.split(":", 1)[1])

        def slow(done: int, total: int) -> None:
            time.sleep(pause)
            if progress is not None:
                progress(done, total)

        return slow

    def _load(self, job: Job) -> PreparedMesh:
        """The mesh of ``job``: its verified prepared entry from the store, else parsed from
        the job's bytes (and its entry written: now for an upload, after the reply for a
        render)."""
        shared = self.shared if job.stored else None
        if shared is not None and job.kind == "render":
            stored = shared.load(job.mesh_id, job.space)
            if stored is not None and len(stored.mesh.faces) <= self.renderer.max_faces:
                return self.renderer.adopt(stored)
        data = job.data
        if data is None and job.path is not None:  # a staged upload
            data = Path(job.path).read_bytes()
        elif data is None and shared is not None:  # a render by id: the pool sent no bytes
            data = shared.read_mesh(job.mesh_id, job.space)
        if data is None:
            raise RenderError(f"worker {self.config.index} was sent no bytes for mesh {job.mesh_id}")
        prepared = self.renderer.load(data, job.fmt, model=job.model)
        if prepared.mesh.content_hash != job.mesh_id:
            raise RenderError(f"worker {self.config.index}: mesh {job.mesh_id} arrived as "
                              f"{prepared.mesh.content_hash} (format {job.fmt!r})")
        if shared is not None and job.kind == "stats":  # an upload: the entry is stored next
            shared.save(prepared, job.space, must_exist=False)
        elif shared is not None:
            self._unsaved = (prepared, job.space)
        return prepared

    def after_reply(self) -> None:
        """Write the prepared entry of a stored mesh the last job had to parse (its reply is
        sent: the client does not wait for this, the next job does)."""
        if self._unsaved is not None and self.shared is not None:
            prepared, space = self._unsaved
            self._unsaved = None
            self.shared.save(prepared, space, must_exist=True)

    def close(self) -> None:
        self.renderer.close()


def mesh_stats(prepared: PreparedMesh) -> MeshStats:
    mesh, features = prepared.mesh, prepared.features
    boundary, non_manifold = len(features.boundary_edges), len(features.non_manifold_edges)
    return MeshStats(
        vertices=len(mesh.vertices), faces=len(mesh.faces),
        bounds=[[round(float(x), 6) for x in row] for row in mesh.bounds],
        boundary_edges=boundary, non_manifold_edges=non_manifold,
        crease_edges=len(crease_edges(features, DEFAULT_CREASE_DEG)),
        watertight=boundary == 0 and non_manifold == 0,
        material_boundary_edges=len(prepared.material_boundary),
        **asset_summary(mesh),
    )


def inject(fault: str) -> None:
    """Test-only faults: ``crash`` (SIGSEGV), ``hang`` (never returns), ``sleep:S``
    (``frame_sleep:S``, S seconds after each view, is :meth:`Worker._frames`'s;
    ``reply_crash``, SIGSEGV once the body is in the reply buffer, is :func:`main`'s)."""
    if fault == "crash":
        os.kill(os.getpid(), signal.SIGSEGV)
    elif fault == "hang":
        while True:
            time.sleep(3600)
    elif fault.startswith("sleep:"):
        time.sleep(float(fault.split(":", 1)[1]))

"""The render pool: N worker processes, a bounded queue, deadlines, crash recovery.

Lives on the event loop of the API process. A job waits in one FIFO queue (at most
``queue_depth``; beyond that :class:`Unavailable` at once, a 503 with Retry-After) until an
idle worker takes it, mesh affinity first (:mod:`service.pool.dispatch`). A worker runs one job
at a time under ``render_timeout_s``: past it the worker is killed and replaced and that
job alone fails with :class:`RenderTimeout`. A worker that dies mid-job any other way (a
signal from outside such as the OOM killer's SIGKILL, a driver crash) is replaced, and its
job goes back to the head of the queue once, for the next free worker: a render is
idempotent. A job that crashes a second worker fails with :class:`WorkerCrashed` and its
fingerprint is quarantined for ``poison_ttl_s`` (:mod:`service.pool.quarantine`): the same
job asked again fails at once instead of killing worker after worker. Restarts, retries
and quarantines are counted and logged.
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from api_schemas.health import Readiness, WorkerState
from renderer.errors import InkmeshError, RenderTimeout
from service.errors import Unavailable, WorkerCrashed
from service.logs import bind, job_fields, request_id
from service.metrics import Metrics
from service.pool.deadline import deadline_s
from service.pool.dispatch import IdleWorker, assign
from service.pool.process import WorkerProcess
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
from service.pool.quarantine import Quarantine, fingerprint
from service.pool.slots import Pending, Slot, describe_exit, error_of, log_fields
from service.settings import Settings
from service.store import shared_prepared
from service.timeline import stamp

log = logging.getLogger("inkmesh.pool")
_MAX_BACKOFF_S = 30.0
_STOP_TIMEOUT_S = 5.0


@dataclass
class RenderPool:
    settings: Settings
    metrics: Metrics
    _slots: list[Slot] = field(default_factory=list)
    _queue: deque[Pending] = field(default_factory=deque)
    _head_skips: int = 0
    _closing: bool = False
    _loop: asyncio.AbstractEventLoop | None = None
    _poison: Quarantine = field(init=False)

    def __post_init__(self) -> None:
        self._poison = Quarantine(self.settings.poison_ttl_s)

    # -- lifecycle -------------------------------------------------------------------------

    async def start(self) -> None:
        self._loop = asyncio.get_running_loop()
        self._slots = [Slot(i) for i in range(self.settings.workers)]
        for slot in self._slots:
            self._spawn(slot)
        self._gauges()

    async def close(self, grace_s: float) -> None:
        """Stop taking jobs, let queued and running ones finish within ``grace_s``, stop workers."""
        self._closing = True
        loop = asyncio.get_running_loop()
        end = loop.time() + grace_s
        while (self._queue or any(s.current for s in self._slots)) and loop.time() < end:
            await asyncio.sleep(0.05)
        while self._queue:
            self._fail(self._queue.popleft(), Unavailable("the service is shutting down", retry_after_s=self.settings.retry_after_s))
        for slot in self._slots:
            if slot.current is not None:
                self._fail(slot.current, Unavailable("the service stopped before this render finished",
                                                     retry_after_s=self.settings.retry_after_s))
                slot.current = None
            if slot.proc is not None:
                try:
                    slot.proc.send(None)
                except OSError:
                    pass
        procs = [s.proc for s in self._slots if s.proc is not None]
        done = await asyncio.gather(*(asyncio.to_thread(p.join, _STOP_TIMEOUT_S) for p in procs))
        for proc, finished in zip(procs, done, strict=True):
            if not finished:
                proc.kill()
                await asyncio.to_thread(proc.join, _STOP_TIMEOUT_S)
        for slot in self._slots:
            slot.state, slot.proc = "stopped", None
        self._gauges()

    # -- jobs ------------------------------------------------------------------------------

    async def run(self, job: Job, *, load: Callable[[], bytes] | None = None,
                  progress: Callable[[int, int], None] | None = None) -> Rendered | Stats:
        """Run ``job`` on a worker. ``load`` supplies the mesh bytes if the worker lacks them;
        ``progress(done, total)`` is called (on the loop) when a worker takes the job and
        after each view. Cancelling the awaiting task withdraws the job or stops its worker.

        Raises the renderer's errors as the worker reported them, or :class:`Unavailable`,
        :class:`RenderTimeout`, :class:`WorkerCrashed`.
        """
        stamp("pool.run")
        loop = asyncio.get_running_loop()
        retry = self.settings.retry_after_s
        bind(mesh_id=job.mesh_id)
        if job.request_id is None:
            job = replace(job, request_id=request_id())
        if self._closing:
            self.metrics.rejected.labels("shutting_down").inc()
            raise Unavailable("the service is shutting down", retry_after_s=retry)
        # the fingerprint (the request as JSON, hashed) only when something is quarantined
        quarantined = self._poison.remaining(fingerprint(job), loop.time()) if self._poison else 0.0
        if quarantined:
            self.metrics.rejected.labels("quarantined").inc()
            raise WorkerCrashed(
                f"this mesh with these params crashed two workers in a row, so it is quarantined "
                f"for {quarantined:.0f} s more (INKMESH_POISON_TTL_S) and was not run again; change "
                "the params (a smaller output, other line types) or the mesh, and report it")
        if not self._idle() and len(self._queue) >= self.settings.queue_depth:
            self.metrics.rejected.labels("queue_full").inc()
            raise Unavailable(
                f"all {len(self._slots)} workers are busy and {len(self._queue)} requests are "
                f"waiting (the queue holds {self.settings.queue_depth}); retry after {retry} s",
                retry_after_s=retry)
        pending = Pending(job, loop.create_future(), load, loop.time(), progress=progress)
        pending.timer = loop.call_later(deadline_s(self.settings, job), self._expire, pending)
        self._queue.append(pending)
        self._dispatch()
        try:
            reply = await pending.future
            stamp("pool.resumed")
        except asyncio.CancelledError:
            self._withdraw(pending)
            raise
        if isinstance(reply, Failed):
            raise error_of(reply)
        return reply

    def _dispatch(self) -> None:
        while self._queue:
            idle = [IdleWorker(s.index, s.held) for s in self._slots if s.state == "ready"]
            choice = assign([p.job.mesh_id for p in self._queue], idle,
                            window=max(2, len(self._slots)), head_skips=self._head_skips)
            if choice is None:
                break
            index, position = choice
            self._head_skips = 0 if position == 0 else self._head_skips + 1
            pending = self._queue[position]
            del self._queue[position]
            self._begin(self._slots[index], pending)
        self._gauges()

    def _begin(self, slot: Slot, pending: Pending) -> None:
        assert self._loop is not None and slot.proc is not None
        if pending.timer is not None:
            pending.timer.cancel()
        self.metrics.queue_wait_seconds.observe(self._loop.time() - pending.enqueued)
        job = pending.job
        try:
            if job.mesh_id in slot.held:
                job = replace(job, data=None)  # it has the mesh: do not ship the bytes
            elif job.data is None and pending.load is not None:
                job = replace(job, data=pending.load())
        except InkmeshError as exc:
            self._fail(pending, exc)
            return
        slot.current, slot.state, slot.started = pending, "busy", time.perf_counter()
        slot.deadline = self._loop.call_later(deadline_s(self.settings, job), self._overrun, slot)
        try:
            slot.proc.send(job)
            stamp("pool.sent")
        except OSError:
            pass  # the worker is gone: its reader reports the exit and this job fails there
        if pending.progress is not None:
            pending.progress(0, job.request.frames if job.request is not None else 1)

    # -- events from workers (loop thread) -------------------------------------------------

    def _on_message(self, proc: WorkerProcess, message: object) -> None:
        stamp("pool.message")
        slot = self._slot_of(proc)
        if slot is None:
            return
        if isinstance(message, Ready):
            slot.state, slot.renderer, slot.failures, slot.detail = "ready", message.renderer, 0, None
            log.info("worker %d ready (pid %s, %s)", slot.index, proc.pid, message.renderer)
        elif isinstance(message, StartFailed):
            slot.detail = message.message
            log.error("worker %d could not start: %s", slot.index, message.message)
        elif isinstance(message, Progress):
            if slot.current is not None and slot.current.progress is not None:
                slot.current.progress(message.done, message.total)
            return
        elif isinstance(message, (Rendered, Stats, Failed)):
            self._finish(slot, message)
        self._dispatch()

    def _finish(self, slot: Slot, reply: Reply) -> None:
        if slot.deadline is not None:
            slot.deadline.cancel()
        pending, slot.current = slot.current, None
        slot.held, slot.state = frozenset(reply.held), "ready"
        kind = pending.job.kind if pending else "render"
        self.metrics.render_seconds.labels(kind).observe(time.perf_counter() - slot.started)
        if isinstance(reply, (Rendered, Stats)):
            (self.metrics.mesh_parses if reply.parsed else self.metrics.mesh_cache_hits).inc()
        if pending is not None and not pending.future.done():
            pending.future.set_result(reply)

    def _on_exit(self, proc: WorkerProcess, exitcode: int | None) -> None:
        slot = self._slot_of(proc)
        if slot is None:
            return
        if slot.deadline is not None:
            slot.deadline.cancel()
        slot.proc, slot.held, slot.renderer = None, frozenset(), None
        if self._closing:
            slot.state = "stopped"
            self._gauges()
            return
        how = describe_exit(exitcode)
        was_starting = slot.state in ("starting", "restarting", "failed")
        reason = slot.kill_reason or ("start_failed" if was_starting else "crash")
        crashed, slot.current = slot.current, None
        if crashed is not None:
            self._crashed(crashed, how)
        slot.restarts += 1
        self.metrics.worker_restarts.labels(reason).inc()
        log.warning("worker %d (pid %s) %s: %s; restarting", slot.index, proc.pid,
                    {"timeout": "overran its deadline and was killed", "crash": "died",
                     "start_failed": "failed to start"}[reason], how, extra=log_fields(crashed, slot))
        slot.kill_reason = None
        if reason == "start_failed":
            slot.state, slot.failures = "failed", slot.failures + 1
            delay = min(_MAX_BACKOFF_S, 2.0 ** (slot.failures - 1))
            assert self._loop is not None
            self._loop.call_later(delay, self._respawn_failed, slot)
        else:
            self._spawn(slot)
        self._gauges()

    def _crashed(self, pending: Pending, how: str) -> None:
        """The worker running ``pending`` died (not of its deadline): retry it once, at the
        head of the queue; a second crash fails it and quarantines its fingerprint."""
        assert self._loop is not None
        if pending.future.done():  # its client gave up: nothing to retry
            return
        pending.crashes += 1
        fields = job_fields(pending.job.request_id, pending.job.mesh_id, None)
        if pending.crashes == 1:
            self.metrics.job_retries.inc()
            log.warning("job %s requeued at the head after its worker died (%s)", pending.job.kind, how,
                        extra=fields)
            pending.enqueued = self._loop.time()
            pending.timer = self._loop.call_later(self.settings.render_timeout_s, self._expire, pending)
            self._queue.appendleft(pending)
            self._head_skips = 0
            return
        self._poison.add(fingerprint(pending.job), self._loop.time())
        self.metrics.quarantined.inc()
        log.error("job %s crashed a second worker (%s): quarantined for %s s", pending.job.kind, how,
                  self.settings.poison_ttl_s, extra=fields)
        self._fail(pending, WorkerCrashed(
            f"the render crashed two workers in a row (the last one {how}); both were replaced. "
            f"This mesh with these params is quarantined for {self.settings.poison_ttl_s} s "
            "(INKMESH_POISON_TTL_S): change the params or the mesh, and report them"))

    def _overrun(self, slot: Slot) -> None:
        pending = slot.current
        if pending is None or slot.proc is None:
            return
        self._fail(pending, RenderTimeout(
            f"the render took longer than the {deadline_s(self.settings, pending.job):g} s deadline and "
            "was stopped; lower output.width/height or antialias, render fewer views, or send a "
            "smaller mesh"))
        slot.current, slot.state, slot.kill_reason = None, "restarting", "timeout"
        slot.proc.kill()
        self._gauges()

    def _expire(self, pending: Pending) -> None:
        if pending in self._queue:
            self._queue.remove(pending)
            self.metrics.rejected.labels("queue_timeout").inc()
            self._fail(pending, Unavailable(
                f"no worker became free within {deadline_s(self.settings, pending.job):g} s; retry later",
                retry_after_s=self.settings.retry_after_s))
            self._gauges()

    # -- helpers ---------------------------------------------------------------------------

    def _spawn(self, slot: Slot) -> None:
        assert self._loop is not None
        slot.state = "starting" if slot.restarts == 0 else "restarting"
        slot.proc = WorkerProcess(self._config(slot.index), self._loop,
                                  on_message=self._on_message, on_exit=self._on_exit)
        slot.proc.start()

    def _respawn_failed(self, slot: Slot) -> None:
        if not self._closing and slot.proc is None:
            self._spawn(slot)
            slot.state = "failed"  # stays "failed" (with its detail) until Ready

    def _config(self, index: int) -> WorkerConfig:
        s = self.settings
        return WorkerConfig(index=index, cache_size=s.worker_cache_size, max_faces=s.max_faces,
                            stencil_max_faces=s.stencil_max_faces, max_bytes=s.max_upload_bytes, memory_mb=s.worker_memory_mb,
                            egl_device=s.egl_device, llvmpipe_threads=s.worker_llvmpipe_threads, png_level=s.png_level,
                            fault_injection=s.fault_injection, log_level=s.log_level, log_format=s.log_format,
                            max_svg_bytes=s.max_svg_bytes, shared=shared_prepared(s))

    def _slot_of(self, proc: WorkerProcess) -> Slot | None:
        for slot in self._slots:
            if slot.proc is proc:
                return slot
        return None

    def _idle(self) -> bool:
        return any(s.state == "ready" for s in self._slots)

    def _withdraw(self, pending: Pending) -> None:
        for slot in self._slots:  # running: tell its worker to stop after the current view
            if slot.current is pending and slot.proc is not None:
                try:
                    slot.proc.send(Cancel())
                except OSError:
                    pass
        if pending in self._queue:
            self._queue.remove(pending)
            if pending.timer is not None:
                pending.timer.cancel()
            self._gauges()

    def _fail(self, pending: Pending, exc: Exception) -> None:
        if pending.timer is not None:
            pending.timer.cancel()
        if not pending.future.done():
            pending.future.set_exception(exc)

    def _gauges(self) -> None:
        self.metrics.queue_depth.set(len(self._queue))
        self.metrics.workers_busy.set(sum(s.state == "busy" for s in self._slots))
        self.metrics.workers_ready.set(sum(s.state in ("ready", "busy") for s in self._slots))

    # -- status ----------------------------------------------------------------------------

    def worker_pids(self) -> dict[int, tuple[str, int | None]]:
        """Worker index -> (state, pid): for operators' tools and tests that kill one."""
        return {s.index: (s.state, s.proc.pid if s.proc is not None else None) for s in self._slots}

    @property
    def ready(self) -> bool:
        return bool(self._slots) and not self._closing and all(s.state in ("ready", "busy") for s in self._slots)

    def status(self) -> Readiness:
        workers = [WorkerState(index=s.index, state=s.state, renderer=s.renderer,
                               restarts=s.restarts, detail=s.detail) for s in self._slots]
        renderer = next((s.renderer for s in self._slots if s.renderer), None)
        return Readiness(status="ready" if self.ready else "starting", renderer=renderer, workers=workers)

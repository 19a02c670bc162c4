"""Running render jobs in the background: ``Prefer: respond-async`` on a render route.

:meth:`JobRunner.accept` writes a ``queued`` record and starts a task on the API process's
loop that runs the job on the pool like a synchronous render; the pool's progress (a worker
took it, each view done) is written to the record, so ``GET /v1/jobs/{id}`` on any replica
shows ``done``/``total`` growing. The result's bytes (or the problem+json the synchronous
request would have got) end the job. :meth:`cancel` marks it ``cancelled`` and cancels the
task, which withdraws it from the queue or stops its worker after the current view; a
replica that runs a job cancelled elsewhere sees the mark at its next progress and stops.
"""

from __future__ import annotations

import asyncio
import json
import logging
import time
import uuid
from collections.abc import Callable

from fastapi.concurrency import run_in_threadpool

from renderer.errors import InkmeshError
from service.http.problems import problem_for
from service.jobs import JobRecord, JobStore
from service.pool.pool import RenderPool
from service.pool.protocol import Job, Rendered
from service.settings import Settings

log = logging.getLogger("inkmesh.jobs")


class JobRunner:
    def __init__(self, store: JobStore, pool: RenderPool, settings: Settings) -> None:
        self.store = store
        self.pool = pool
        self.settings = settings
        self._tasks: dict[str, asyncio.Task[None]] = {}

    async def accept(self, job: Job, *, load: Callable[[], bytes] | None, instance: str,
                     space: str | None = None) -> JobRecord:
        """Record ``job`` (kind ``render``) as queued and start it; its record. ``space``: the
        key name that asked (None without keys); the job is that key's alone."""
        assert job.request is not None
        record = JobRecord(id=uuid.uuid4().hex, state="queued", done=0, total=job.request.frames,
                           expires=time.time() + self.settings.job_ttl_s, space=space)
        await run_in_threadpool(self.store.put, record)
        task = asyncio.create_task(self._run(record, job, load, instance), name=f"inkmesh-job-{record.id}")
        self._tasks[record.id] = task
        task.add_done_callback(lambda _: self._tasks.pop(record.id, None))
        return record

    async def cancel(self, record: JobRecord) -> JobRecord:
        """Mark an unfinished job cancelled and stop it if it runs here."""
        if record.finished:
            return record
        record = record.but(state="cancelled")
        await run_in_threadpool(self.store.put, record)
        task = self._tasks.get(record.id)
        if task is not None:
            task.cancel()
        return record

    async def close(self) -> None:
        """Cancel the jobs still running here (shutdown): they are recorded as failed."""
        tasks = list(self._tasks.values())
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)

    async def _run(self, record: JobRecord, job: Job, load: Callable[[], bytes] | None, instance: str) -> None:
        latest = record
        task = asyncio.current_task()

        def progress(done: int, total: int) -> None:
            # on the loop, from the pool; a store failure must not reach the pool
            nonlocal latest
            try:
                stored = self.store.get(record.id)
                if stored is None or stored.state == "cancelled":
                    if task is not None:
                        task.cancel()
                    return
                latest = latest.but(state="running", done=done, total=total)
                self.store.put(latest)
            except InkmeshError as exc:
                log.warning("job %s: progress not recorded: %s", record.id, exc)

        try:
            reply = await self.pool.run(job, load=load, progress=progress)
        except asyncio.CancelledError:
            stored = await run_in_threadpool(self.store.get, record.id)
            if stored is not None and not stored.finished:  # cancelled by shutdown, not by DELETE
                await run_in_threadpool(self.store.put, latest.but(state="failed", error=_stopped(instance)))
            return
        except InkmeshError as exc:
            body = json.loads(bytes(problem_for(exc, instance).body))
            await self._end(latest.but(state="failed", error=body))
            return
        except Exception:
            log.exception("job %s failed unexpectedly", record.id)
            await self._end(latest.but(state="failed", error=_internal(instance)))
            return
        assert isinstance(reply, Rendered)
        await self._end(latest.but(state="done", done=latest.total, media_type=reply.media_type,
                                   headers=dict(reply.headers)), reply.body)

    async def _end(self, record: JobRecord, body: bytes | None = None) -> None:
        try:
            stored = await run_in_threadpool(self.store.get, record.id)
            if stored is None or stored.state == "cancelled":
                return
            if body is None:
                await run_in_threadpool(self.store.put, record)
            else:
                await run_in_threadpool(self.store.put_result, record, body)
        except InkmeshError as exc:
            log.error("job %s: its end could not be recorded: %s", record.id, exc)


def _stopped(instance: str) -> dict[str, object]:
    return {"type": "urn:inkmesh:problem:unavailable", "title": "Service busy", "status": 503,
            "detail": "the service stopped before this job finished; submit it again", "instance": instance}


def _internal(instance: str) -> dict[str, object]:
    return {"type": "urn:inkmesh:problem:internal", "title": "Internal error", "status": 500,
            "detail": "the server hit an unexpected error; it is logged on the server side", "instance": instance}

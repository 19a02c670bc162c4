"""The deadline of one job: ``render_timeout_s`` for one view, plus ``frame_timeout_s`` for
every further view (frame) of a multi-view request, so a 36-frame turntable gets
30 + 35 × 5 = 205 s with the defaults. It bounds both the job's wait in the queue and its
run in a worker; past it the worker is killed and the request gets 504."""

from __future__ import annotations

from service.pool.protocol import Job
from service.settings import Settings


def deadline_s(settings: Settings, job: Job) -> float:
    frames = job.request.frames if job.request is not None else 1
    return settings.render_timeout_s + (frames - 1) * settings.frame_timeout_s

"""Messages between the pool (API process) and a worker process, over one duplex pipe.

API -> worker: a :class:`Job` (or ``None``: finish and exit); while a multi-view job runs,
:class:`Cancel` (stop it: the worker answers :class:`Failed` after the current view).
worker -> API: :class:`Ready` or :class:`StartFailed` once, then per job any number of
:class:`Progress` (after each view of a multi-view job) and one reply: :class:`Rendered`,
:class:`Stats` or :class:`Failed`.

A :class:`Rendered` body usually travels beside the pipe, in the worker's reply buffer
(:mod:`service.pool.reply_buffer`): the message then says only how long it is.

Every reply carries ``held``, the mesh ids the worker's cache holds after the job, so the
dispatcher's view of each worker is exact (a worker handles one job at a time).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from api_schemas.meshes import MeshStats
from api_schemas.request import RenderRequest
from service.store.prepared import SharedPrepared

JobKind = Literal["render", "stats"]


@dataclass(frozen=True)
class WorkerConfig:
    """What a worker needs to start; plain data, pickled across ``spawn``."""

    index: int
    cache_size: int
    max_faces: int
    stencil_max_faces: int
    max_bytes: int
    memory_mb: int
    egl_device: int | None
    llvmpipe_threads: int | None
    png_level: int
    fault_injection: bool
    max_svg_bytes: int = 64 * 2**20
    log_level: str = "info"
    log_format: str = "text"  # service.logs.LogFormat
    shared: SharedPrepared | None = None  # where prepared meshes are shared; None: not at all


@dataclass(frozen=True)
class Job:
    kind: JobKind
    mesh_id: str
    fmt: str
    data: bytes | None  # the mesh file; None when the worker already holds ``mesh_id``
    request: RenderRequest | None  # for kind "render"
    fault: str | None = None  # test-only fault, honoured when the worker's config allows
    model: str | None = None  # in a .zip upload holding several models: which one
    request_id: str | None = None  # of the HTTP request, for the worker's log lines
    space: str | None = None  # the mesh's store space (service.store.spaces), for its prepared entry
    stored: bool = False  # the mesh is in the store (render by id, upload): share its prepared entry
    path: str | None = None  # the mesh file on this machine's disk when ``data`` is None (a staged upload)


@dataclass(frozen=True)
class Cancel:
    """Stop the job in progress (its request was cancelled)."""


@dataclass(frozen=True)
class Progress:
    done: int  # views rendered
    total: int


@dataclass(frozen=True)
class Ready:
    renderer: str
    gl_version: str


@dataclass(frozen=True)
class StartFailed:
    message: str


@dataclass(frozen=True)
class Rendered:
    body: bytes
    media_type: str
    renderer: str
    parsed: bool
    held: tuple[str, ...]
    headers: dict[str, str] = field(default_factory=dict)  # that belong to the bytes (a sprite's frames)
    buffered: int | None = None  # body's length when it was sent in the reply buffer (body is then empty)


@dataclass(frozen=True)
class Stats:
    stats: MeshStats
    parsed: bool
    held: tuple[str, ...]


@dataclass(frozen=True)
class Failed:
    error: str  # class name in renderer.errors: MeshError, UnsupportedFormat, LimitExceeded, ...
    message: str
    held: tuple[str, ...]


Reply = Rendered | Stats | Failed

"""The ``mesh`` part of a multipart request: format, id, and its bytes, streamed. No parsing
here: the API process only hashes untrusted bytes; workers parse them.

Starlette spools a file part to a temporary file as the body arrives; from there it is read
in ``CHUNK`` pieces, hashed as it goes and counted against ``INKMESH_MAX_UPLOAD_BYTES``:

- :func:`stage_upload` (``POST /v1/meshes``) copies it into a file the store staged
  (:meth:`~service.store.MeshStore.stage`), which the worker parses from disk and the store
  then moves into place: the mesh is never held whole in the API process's memory;
- :func:`read_upload` (``POST /v1/render``, whose worker needs the bytes in its job) reads it
  into one ``bytes``, once.

Over the limit: :class:`LimitExceeded` (413) naming it, and the staged file is deleted.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

from fastapi import UploadFile
from fastapi.concurrency import run_in_threadpool

from renderer.errors import LimitExceeded, MeshError, UnsupportedFormat
from renderer.mesh import content_hasher, detect_format, supported_formats
from service.settings import Settings

MESH_PART = ("Mesh file: OBJ, STL, PLY, OFF, GLB, glTF (buffers embedded), 3MF, or a .zip holding a model and "
             "the files it references (OBJ + MTL + images, glTF + .bin + images). The file name's extension "
             "names the format.")
MODEL_PART = ("In a .zip upload holding more than one model file: the path of the one to use, as in the archive. "
              "A single-file upload is its own model: there the field has no effect.")
FORMAT_PART = "Mesh format (`obj`, `stl`, ...) when the file name has no usable extension."
CHUNK = 1 << 20


@dataclass(frozen=True)
class Upload:
    mesh_id: str  # renderer.mesh.content_hash of the bytes, format and model
    fmt: str
    data: bytes
    model: str | None = None  # the chosen model of a .zip upload


@dataclass(frozen=True)
class StagedUpload:
    mesh_id: str  # renderer.mesh.content_hash of the bytes, format and model
    fmt: str
    path: Path  # the staged file holding the bytes; consumed by MeshStore.put_file
    size: int  # bytes
    model: str | None = None


async def read_upload(mesh: UploadFile, fmt: str | None, settings: Settings, model: str | None = None) -> Upload:
    """The part's bytes in memory (one read of the spooled part: no second copy)."""
    detected, model = _format(mesh, fmt, model)
    hasher = content_hasher(detected, model=model)

    def read() -> bytes:
        size = mesh.file.seek(0, 2)
        _check_size(size, settings.max_upload_bytes)
        mesh.file.seek(0)
        data = mesh.file.read(size)
        hasher.update(data)
        return data

    data = await run_in_threadpool(read)
    return Upload(hasher.hexdigest(), detected, data, model)


async def stage_upload(mesh: UploadFile, fmt: str | None, settings: Settings, staged: Path,
                       model: str | None = None) -> StagedUpload:
    """The part copied to the (empty) file ``staged`` in pieces, hashed as it goes; on any
    error (over the limit, empty) ``staged`` is deleted."""
    try:
        detected, model = _format(mesh, fmt, model)
        hasher = content_hasher(detected, model=model)

        def copy() -> int:
            size = 0
            with staged.open("wb") as out:
                for piece in _pieces(mesh.file, settings.max_upload_bytes, hasher):
                    out.write(piece)
                    size += len(piece)
            return size

        size = await run_in_threadpool(copy)
    except BaseException:
        staged.unlink(missing_ok=True)
        raise
    return StagedUpload(hasher.hexdigest(), detected, staged, size, model)


def _format(mesh: UploadFile, fmt: str | None, model: str | None) -> tuple[str, str | None]:
    """The normalised format, and the model choice (None unless a .zip)."""
    name = fmt or mesh.filename or ""
    if not name.strip():
        raise UnsupportedFormat("the mesh part has no file name, so its format is unknown: name the "
                                "file (e.g. bunny.obj) or add a `format` field; supported formats: "
                                + ", ".join(supported_formats()))
    detected = detect_format(name)
    # a single file is its own model (as load_mesh reads it): same file, same id
    return detected, model if detected == "zip" else None


def _pieces(source: BinaryIO, limit: int, hasher: hashlib._Hash) -> Iterator[bytes]:
    """``source`` from its start in pieces of at most ``CHUNK`` bytes, each fed to
    ``hasher``. Raises LimitExceeded past ``limit`` bytes, MeshError when empty."""
    source.seek(0)
    total = 0
    while piece := source.read(CHUNK):
        total += len(piece)
        if total > limit:  # before hashing or writing a byte past it
            _check_size(total, limit)
        hasher.update(piece)
        yield piece
    _check_size(total, limit)


def _check_size(size: int, limit: int) -> None:
    if size > limit:
        raise LimitExceeded(f"mesh upload is over {limit:,} bytes, the limit (INKMESH_MAX_UPLOAD_BYTES)")
    if size == 0:
        raise MeshError("mesh file is empty (0 bytes)")

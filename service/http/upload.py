"""The ``mesh`` part of a multipart request: bytes, format, id. No parsing here: the API
process only hashes untrusted bytes; workers parse them."""

from __future__ import annotations

from dataclasses import dataclass

from fastapi import UploadFile

from renderer.errors import LimitExceeded, MeshError, UnsupportedFormat
from renderer.mesh import content_hash, detect_format, supported_formats
from service.settings import Settings

MESH_PART = "Mesh file: OBJ, STL, PLY, OFF, GLB, glTF (buffers embedded), 3MF. The file name's extension names the format."
FORMAT_PART = "Mesh format (`obj`, `stl`, ...) when the file name has no usable extension."


@dataclass(frozen=True)
class Upload:
    mesh_id: str  # renderer.mesh.content_hash of the bytes and format
    fmt: str
    data: bytes


async def read_upload(mesh: UploadFile, fmt: str | None, settings: Settings) -> Upload:
    name = fmt or mesh.filename or ""
    if not name.strip():
        raise UnsupportedFormat("the mesh part has no file name, so its format is unknown: name the "
                                "file (e.g. bunny.obj) or add a `format` field; supported formats: "
                                + ", ".join(supported_formats()))
    detected = detect_format(name)
    data = await mesh.read(settings.max_upload_bytes + 1)
    if len(data) > settings.max_upload_bytes:
        raise LimitExceeded(f"mesh upload is over {settings.max_upload_bytes:,} bytes, the "
                            "limit (INKMESH_MAX_UPLOAD_BYTES)")
    if not data:
        raise MeshError("mesh file is empty (0 bytes)")
    return Upload(content_hash(data, detected), detected, data)

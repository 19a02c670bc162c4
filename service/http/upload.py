"""The ``mesh`` part of a multipart request: bytes, format, id. No parsing here: the API
process only hashes untrusted bytes; workers parse them."""

from __future__ import annotations

from dataclasses import dataclass

from fastapi import UploadFile

from renderer.errors import LimitExceeded, MeshError, UnsupportedFormat
from renderer.mesh import content_hash, detect_format, supported_formats
from service.settings import Settings

MESH_PART = ("Mesh file: OBJ, STL, PLY, OFF, GLB, glTF (buffers embedded), 3MF, or a .zip holding a model and "
             "the files it references (OBJ + MTL + images, glTF + .bin + images). The file name's extension "
             "names the format.")
MODEL_PART = ("In a .zip upload holding more than one model file: the path of the one to use, as in the archive. "
              "A single-file upload is its own model: there the field has no effect.")
FORMAT_PART = "Mesh format (`obj`, `stl`, ...) when the file name has no usable extension."


@dataclass(frozen=True)
class Upload:
    mesh_id: str  # renderer.mesh.content_hash of the bytes, format and model
    fmt: str
    data: bytes
    model: str | None = None  # the chosen model of a .zip upload


async def read_upload(mesh: UploadFile, fmt: str | None, settings: Settings, model: str | None = None) -> Upload:
    name = fmt or mesh.filename or ""
    if not name.strip():
        raise UnsupportedFormat("the mesh part has no file name, so its format is unknown: name the "
                                "file (e.g. bunny.obj) or add a `format` field; supported formats: "
                                + ", ".join(supported_formats()))
    detected = detect_format(name)
    if detected != "zip":
        model = None  # a single file is its own model (as load_mesh reads it): same file, same id
    data = await mesh.read(settings.max_upload_bytes + 1)
    if len(data) > settings.max_upload_bytes:
        raise LimitExceeded(f"mesh upload is over {settings.max_upload_bytes:,} bytes, the "
                            "limit (INKMESH_MAX_UPLOAD_BYTES)")
    if not data:
        raise MeshError("mesh file is empty (0 bytes)")
    return Upload(content_hash(data, detected, model=model), detected, data, model)

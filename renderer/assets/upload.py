"""One upload: the model file's bytes and format, and the resolver for what it references.

A single file references nothing it can use (its resolver holds no files); a ``.zip`` is
unpacked in memory and the model is picked from it.
"""

from __future__ import annotations

from dataclasses import dataclass

from renderer.assets.archive import ArchiveLimits, folder_of, pick_model, unpack
from renderer.assets.resolver import UploadResolver


@dataclass(frozen=True, eq=False)
class Upload:
    """The model to parse.

    Attributes
    ----------
    data : bytes
        The model file itself (the upload, or the picked member of the archive).
    fmt : str
        Its extension as written (for a zip member) or the upload's format; the caller
        normalises it.
    resolver : UploadResolver
        The files the model may reference.
    """

    data: bytes
    fmt: str
    resolver: UploadResolver


def open_upload(data: bytes, fmt: str, model: str | None, limits: ArchiveLimits) -> Upload:
    """The model of an upload in format ``fmt``; for ``"zip"``, unpacked under ``limits``
    and picked by ``model`` (required when the archive holds several models)."""
    if fmt != "zip":
        return Upload(data, fmt, UploadResolver({}, in_archive=False))
    files = unpack(data, limits)
    name = pick_model(files, model)
    resolver = UploadResolver(files, folder_of(name), in_archive=True)
    return Upload(files[name], name.rsplit(".", 1)[-1].lower(), resolver)

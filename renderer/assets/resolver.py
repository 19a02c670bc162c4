"""The trimesh resolver for files a model references: only the upload's own files, in memory.

A reference resolves relative to the model's folder, as it would on disk. One that is absent,
absolute, or climbs out of the upload with '..' never reaches the file system: it is recorded
in :attr:`UploadResolver.missing` and raises KeyError, which trimesh's readers take as "no such
file" (a texture is dropped, a material library skipped), and the loader turns each record
into a warning.
"""

from __future__ import annotations

import posixpath
import re
from collections.abc import Iterable, Mapping
from urllib.parse import unquote

import trimesh

_ABSOLUTE = re.compile(r"^(/|[A-Za-z]:|[A-Za-z][A-Za-z0-9+.-]*://)")  # /x, C:x, file://x
_IMAGES = frozenset({"png", "jpg", "jpeg", "bmp", "tga", "tif", "tiff", "webp", "gif", "ktx2", "dds"})


class UploadResolver(trimesh.resolvers.Resolver):
    """Files of one upload by path (a zip's files, or none for a single-file upload).

    Parameters
    ----------
    files : mapping of normalised path -> bytes
    folder : str
        The model's folder inside the upload (``""`` at the top).
    in_archive : bool
        Whether the upload is an archive; only changes what the warnings advise.
    """

    def __init__(self, files: Mapping[str, bytes], folder: str = "", *, in_archive: bool) -> None:
        self.files = files
        self.folder = folder
        self.in_archive = in_archive
        self.missing: list[str] = []  # references as written, first miss first, no repeats
        self.fetched: dict[str, bytes] = {}  # references found, in the order asked for

    def get(self, name: str) -> bytes:
        """The bytes of the file ``name`` refers to; KeyError (recorded) when there is none."""
        content = self.find(name)
        if content is None:
            if name not in self.missing:
                self.missing.append(name)
            raise KeyError(name)
        self.fetched.setdefault(name, content)
        return content

    def find(self, name: str) -> bytes | None:
        """The bytes of the file ``name`` refers to, or None; records nothing."""
        for candidate in (name, unquote(name)):  # glTF URIs are percent-encoded, OBJ names not
            path = self._path(candidate)
            if path is not None and path in self.files:
                return self.files[path]
        return None

    def keys(self) -> Iterable[str]:
        prefix = f"{self.folder}/" if self.folder else ""
        return [k[len(prefix) :] for k in self.files if k.startswith(prefix)]

    def write(self, name: str, data: str | bytes) -> None:
        raise PermissionError(f"uploads are read only (writing {name!r})")

    def namespaced(self, namespace: str) -> UploadResolver:
        folder = self._path(namespace) or ""
        scoped = UploadResolver(self.files, folder, in_archive=self.in_archive)
        scoped.missing, scoped.fetched = self.missing, self.fetched  # one record per load
        return scoped

    def warnings(self) -> list[str]:
        """One sentence per missing reference: what it is, and what was done instead."""
        where = "archive" if self.in_archive else "upload"
        advice = (
            "add it to the archive with a path relative to the model"
            if self.in_archive
            else "upload a .zip holding the model and the files it references"
        )
        return [
            f"{kind_of(name)} {name!r} {_why(self._path(name), where)}; {_fallback(name)} ({advice})"
            for name in self.missing
        ]

    def _path(self, name: str) -> str | None:
        """Normalised path of ``name`` inside the upload, or None if it points outside."""
        name = name.strip().replace("\\", "/")
        if not name or _ABSOLUTE.match(name):
            return None
        path = posixpath.normpath(posixpath.join(self.folder, name))
        return None if path == ".." or path.startswith("../") else path


def kind_of(name: str) -> str:
    """What a referenced file is, by its extension: "texture", "material library" or "file"."""
    ext = name.rsplit(".", 1)[-1].lower()
    return "texture" if ext in _IMAGES else "material library" if ext == "mtl" else "file"


def _why(path: str | None, where: str) -> str:
    return f"points outside the {where}" if path is None else f"is not in the {where}"


def _fallback(name: str) -> str:
    kind = kind_of(name)
    if kind == "texture":
        return "its material keeps its flat color"
    if kind == "material library":
        return "the model is read without its materials"
    return "it is left out"

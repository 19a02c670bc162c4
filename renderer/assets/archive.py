"""Zip uploads unpacked in memory, under hard limits, refusing what could escape or explode.

One set of limits serves both a ``.zip`` upload (a model with the files it references) and a
3MF container (a zip by design). Checks run on the central directory before anything is
decompressed, in this order: entry count, total uncompressed bytes, each entry's compression
ratio, then each name (path, link, kind); an entry that unpacks to a zip is refused too.
``zipfile`` never yields more than an entry's declared size (a lying header fails its CRC
check), so the declared sizes bound memory.

::

    LimitExceeded  too many entries, too many bytes, an entry compressed too well
    MeshError      not a zip, absolute or '..' paths, links, nested archives, encryption,
                   duplicate names, no model or several without ``model`` naming one
"""

from __future__ import annotations

import io
import posixpath
import re
import stat
import zipfile
from collections.abc import Iterable
from dataclasses import dataclass

from renderer.errors import LimitExceeded, MeshError

MODEL_EXTENSIONS = frozenset({"obj", "stl", "ply", "off", "glb", "gltf"})
ARCHIVE_EXTENSIONS = frozenset({"zip", "3mf", "7z", "rar", "tar", "gz", "tgz", "bz2", "xz", "zst"})
_ZIP_MAGIC = b"PK\x03\x04"
_JUNK_FOLDER = "__MACOSX/"  # macOS resource forks beside every file: never read
_DRIVE = re.compile(r"^[A-Za-z]:")


@dataclass(frozen=True)
class ArchiveLimits:
    """Hard limits on a zip upload or a 3MF container.

    Attributes
    ----------
    max_entries : int
        Entries in the central directory, folders and skipped entries included.
    max_bytes : int
        Sum of the declared uncompressed sizes (the upload limit).
    max_ratio : float
        Uncompressed / compressed size of one entry, checked on entries larger than
        ``ratio_floor`` bytes (small entries cannot hurt, and whitespace compresses well).
    """

    max_entries: int = 1000
    max_bytes: int = 200 * 2**20
    max_ratio: float = 200.0
    ratio_floor: int = 1 << 20


def open_archive(data: bytes, limits: ArchiveLimits, label: str) -> zipfile.ZipFile:
    """The archive, its central directory checked against ``limits`` (count, bytes, ratio).

    ``label`` names the file kind in the parse error ("3MF", "zip archive").

    Raises
    ------
    MeshError
        ``data`` is not a zip archive.
    LimitExceeded
        Over a limit; the message names it.
    """
    try:
        archive = zipfile.ZipFile(io.BytesIO(data))
    except (zipfile.BadZipFile, ValueError) as exc:
        raise MeshError(f"could not parse the file as {label}: not a valid zip archive ({exc})") from exc
    entries = archive.infolist()
    if len(entries) > limits.max_entries:
        raise LimitExceeded(
            f"archive has {len(entries):,} entries; the limit is {limits.max_entries:,}: "
            "zip only the model and the files it references"
        )
    expanded = sum(info.file_size for info in entries)
    if expanded > limits.max_bytes:
        raise LimitExceeded(f"archive expands to {expanded:,} bytes; the limit is {limits.max_bytes:,} bytes")
    for info in entries:
        ratio = info.file_size / max(info.compress_size, 1)
        if info.file_size > limits.ratio_floor and ratio > limits.max_ratio:
            raise LimitExceeded(
                f"archive entry {info.filename!r} expands {ratio:,.0f}x ({info.file_size:,} bytes "
                f"from {info.compress_size:,}); the limit is {limits.max_ratio:,.0f}x"
            )
    return archive


def unpack(data: bytes, limits: ArchiveLimits) -> dict[str, bytes]:
    """The files of a zip upload, by normalised path (``"textures/wood.png"``).

    Folders and ``__MACOSX/`` entries are skipped.

    Raises
    ------
    MeshError, LimitExceeded
        As the module docstring lists; the message names the entry and what to do.
    """
    archive = open_archive(data, limits, "zip archive")
    wanted: dict[str, zipfile.ZipInfo] = {}
    for info in archive.infolist():  # every name is checked before anything is decompressed
        if info.is_dir() or info.filename.startswith(_JUNK_FOLDER):
            continue
        name = _checked_name(info)
        if name in wanted:
            raise MeshError(f"archive holds {name!r} twice; keep one copy")
        wanted[name] = info
    files: dict[str, bytes] = {}
    for name, info in wanted.items():
        try:
            content = archive.read(info)
        except (zipfile.BadZipFile, ValueError, NotImplementedError) as exc:
            raise MeshError(f"archive entry {name!r} could not be unpacked: {exc}") from exc
        if content.startswith(_ZIP_MAGIC):
            raise _nested(name)
        files[name] = content
    return files


def pick_model(names: Iterable[str], model: str | None) -> str:
    """The model file to load among ``names``: ``model`` if given, else the only one.

    Raises
    ------
    MeshError
        ``model`` is not in the archive or not a model, or the archive holds no model file
        or several and ``model`` is None.
    """
    models = sorted(n for n in names if _extension(n) in MODEL_EXTENSIONS)
    listed = ", ".join(repr(n) for n in models) or "none"
    if model is not None:
        wanted = posixpath.normpath(model.replace("\\", "/")).lstrip("/")
        if wanted not in models:
            raise MeshError(f"model {model!r} is not a model file in the archive; its model files: {listed}")
        return wanted
    if not models:
        kinds = ", ".join(f".{e}" for e in sorted(MODEL_EXTENSIONS))
        raise MeshError(f"archive holds no model file; put one ({kinds}) in it with the files it references")
    if len(models) > 1:
        raise MeshError(
            f"archive holds {len(models)} model files ({listed}); say which one to load with the "
            "model option, or zip only one"
        )
    return models[0]


def folder_of(name: str) -> str:
    """The folder part of an archive path: ``"a/b.obj"`` -> ``"a"``, ``"b.obj"`` -> ``""``."""
    return posixpath.dirname(name)


def _checked_name(info: zipfile.ZipInfo) -> str:
    """The entry's normalised path; refuses absolute and '..' paths, links, archives, encryption."""
    raw = info.filename
    name = raw.replace("\\", "/")
    if name.startswith("/") or _DRIVE.match(name):
        raise MeshError(
            f"archive entry {raw!r} has an absolute path; zip the model's folder so that entries "
            "are relative (model.obj, textures/wood.png)"
        )
    if ".." in name.split("/"):
        raise MeshError(
            f"archive entry {raw!r} climbs out of the archive with '..'; zip the model's folder so "
            "that every file is inside it"
        )
    if stat.S_ISLNK(info.external_attr >> 16):
        raise MeshError(
            f"archive entry {raw!r} is a symbolic link; links are not followed: put the file itself in the archive"
        )
    if info.flag_bits & 0x1:
        raise MeshError(f"archive entry {raw!r} is encrypted; upload an archive without a password")
    normalised = posixpath.normpath(name)
    if _extension(normalised) in ARCHIVE_EXTENSIONS:
        raise _nested(normalised)
    return normalised


def _nested(name: str) -> MeshError:
    return MeshError(
        f"archive entry {name!r} is itself an archive; nested archives are not unpacked: put "
        "its files in the uploaded archive (a 3MF is uploaded as it is, not zipped)"
    )


def _extension(name: str) -> str:
    """``"a/Model.OBJ"`` -> ``"obj"``; ``""`` for a name without one."""
    base = name.rsplit("/", 1)[-1]
    return base.rsplit(".", 1)[-1].lower() if "." in base else ""

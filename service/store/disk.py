"""The embedded mesh store: one local directory, least recently used evicted past a byte cap.

Layout of a :class:`DiskMeshStore` directory::

    <id>.mesh   the uploaded bytes
    <id>.json   its MeshInfo; written last, so its presence means the entry is complete
    <id>.prep   the prepared mesh (:mod:`renderer.prepared_io`), written by a worker
                (:class:`DiskPrepared`): at upload before the entry, or by the first worker
                that parses the mesh; optional, counted in the entry's size
    k-<hash>/   the same, for the meshes of one API key (its private space, see
                :func:`service.store.space_dir`); another key never sees them

An entry is ``(space, id)``: the same bytes uploaded by two keys are two entries. Eviction
is least recently used over the whole store past ``max_bytes``, and within one space past
``max_space_bytes``.

Each is written to a temporary file in the same directory and renamed into place, so two
concurrent uploads of the same mesh (same id, same bytes) cannot leave a torn file. An
upload streams into such a temporary file (:meth:`DiskMeshStore.stage`) that :meth:`put_file`
renames into place. Workers write ``.prep`` files without telling the store: the store stats
an entry's ``.prep`` on each use and counts it from then on; a ``.prep`` that alone would
take an entry past a cap is deleted (the mesh stays, its workers parse it).
"""

from __future__ import annotations

import logging
import mmap
import os
import threading
from collections import OrderedDict
from collections.abc import Iterable
from pathlib import Path

from api_schemas.meshes import MeshInfo
from renderer.errors import LimitExceeded
from service.errors import NotFound
from service.files import Chunk, temporary_path, write_atomic
from service.store.spaces import space_dir

log = logging.getLogger("inkmesh.store")
Entry = tuple[str, str]  # (space directory name, "" for the shared space; mesh id)


class DiskMeshStore:
    """A directory of meshes holding at most ``max_bytes`` (files and stats together), each
    key's space at most ``max_space_bytes`` (None: only the global cap)."""

    def __init__(self, directory: Path, *, max_bytes: int, max_space_bytes: int | None = None) -> None:
        self.directory = directory
        self.max_bytes = max_bytes
        self.max_space_bytes = max_space_bytes
        self._lock = threading.Lock()
        self._entries: OrderedDict[Entry, tuple[MeshInfo, int]] = OrderedDict()  # oldest first
        self._prepared: dict[Entry, int] = {}  # bytes of each entry's .prep, within its size
        self._space_bytes: dict[str, int] = {}
        self._bytes = 0
        directory.mkdir(parents=True, exist_ok=True)
        self._scan()

    @property
    def total_bytes(self) -> int:
        return self._bytes

    def get(self, mesh_id: str, *, space: str | None = None) -> MeshInfo | None:
        key = (space_dir(space), mesh_id)
        with self._lock:
            entry = self._entries.get(key)
            if entry is None:
                return None
            self._entries.move_to_end(key)
        self._count_prepared(key)
        return entry[0]

    def read(self, mesh_id: str, *, space: str | None = None) -> bytes:
        if self.get(mesh_id, space=space) is None:
            raise NotFound(f"no mesh with id {mesh_id!r}; upload it with POST /v1/meshes")
        try:
            return self._mesh_path((space_dir(space), mesh_id)).read_bytes()
        except FileNotFoundError as exc:  # evicted or deleted between get and read
            raise NotFound(f"mesh {mesh_id!r} was just evicted from the store; upload it again") from exc

    def put(self, info: MeshInfo, data: bytes, *, space: str | None = None) -> None:
        staged = self.stage(space=space)
        try:
            staged.write_bytes(data)
            self.put_file(info, staged, space=space)
        finally:
            staged.unlink(missing_ok=True)

    def stage(self, *, space: str | None = None) -> Path:
        """A new empty temporary file in ``space``'s folder, for an upload to stream into and
        :meth:`put_file` to rename into place (the caller deletes it if it never gets there)."""
        folder = self.directory / space_dir(space)
        folder.mkdir(exist_ok=True)
        return temporary_path(folder, "upload")

    def put_file(self, info: MeshInfo, path: Path, *, space: str | None = None) -> None:
        """Store the mesh file at ``path`` (from :meth:`stage`: moved, not copied) under
        ``info.id``, with a ``.prep`` a worker already wrote for it, evicting old entries past
        the caps. A mesh over a cap is :class:`LimitExceeded` (its ``.prep`` deleted too)."""
        meta = info.model_dump_json().encode()
        key = (space_dir(space), info.id)
        size = path.stat().st_size + len(meta)
        for cap, what in ((self.max_bytes, "the mesh store holds"), (self.max_space_bytes, "one API key's meshes may hold")):
            if cap is not None and size > cap:
                setting = "INKMESH_STORE_MAX_BYTES" if cap == self.max_bytes else "INKMESH_STORE_KEY_MAX_BYTES"
                self._prepared_path(key).unlink(missing_ok=True)
                raise LimitExceeded(f"mesh is {size - len(meta):,} bytes; {what} at most {cap:,} bytes ({setting})")
        os.replace(path, self._mesh_path(key))
        write_atomic(self._meta_path(key), meta)
        with self._lock:
            self._drop_locked(key)
            self._add_locked(key, info, size)
        self._count_prepared(key)
        with self._lock:
            evicted = self._evict_locked(key[0])
        self._unlink_all(evicted, "mesh store full")

    def read_prepared(self, mesh_id: str, *, space: str | None = None) -> mmap.mmap | None:
        return DiskPrepared(self.directory).read_prepared(mesh_id, space=space)

    def write_prepared(self, mesh_id: str, chunks: Iterable[Chunk], *, space: str | None = None,
                       must_exist: bool = True) -> bool:
        return DiskPrepared(self.directory).write_prepared(mesh_id, chunks, space=space, must_exist=must_exist)

    def delete(self, mesh_id: str, *, space: str | None = None) -> bool:
        key = (space_dir(space), mesh_id)
        with self._lock:
            found = self._drop_locked(key)
        if not found:
            return False
        self._unlink(key)
        return True

    def close(self) -> None:
        """Nothing to release: every call opens and closes its own files."""

    def _count_prepared(self, key: Entry) -> None:
        """Count the entry's ``.prep`` as it is on disk now (a worker may have written or
        replaced it); one that alone takes the entry past a cap is deleted."""
        try:
            prep = self._prepared_path(key).stat().st_size
        except FileNotFoundError:
            prep = 0
        with self._lock:
            entry = self._entries.get(key)
            if entry is None or self._prepared.get(key, 0) == prep:
                return
            base = entry[1] - self._prepared.get(key, 0)
            caps = [c for c in (self.max_bytes, self.max_space_bytes if key[0] else None) if c is not None]
            too_big = any(base + prep > cap for cap in caps)
            self._drop_locked(key)
            self._add_locked(key, entry[0], base if too_big else base + prep)
            if not too_big:
                self._prepared[key] = prep
            evicted = self._evict_locked(key[0])
        if too_big:
            self._prepared_path(key).unlink(missing_ok=True)
            log.info("mesh store: prepared mesh of %s (%s bytes) does not fit the caps; not kept", key[1],
                     f"{prep:,}")
        self._unlink_all(evicted, "mesh store full")

    def _unlink_all(self, evicted: list[Entry], why: str) -> None:
        for entry in evicted:
            self._unlink(entry)
            log.info("%s: evicted %s", why, entry[1])

    def _add_locked(self, key: Entry, info: MeshInfo, size: int) -> None:
        self._entries[key] = (info, size)
        self._bytes += size
        self._space_bytes[key[0]] = self._space_bytes.get(key[0], 0) + size

    def _drop_locked(self, key: Entry) -> bool:
        entry = self._entries.pop(key, None)
        self._prepared.pop(key, None)
        if entry is None:
            return False
        self._bytes -= entry[1]
        self._space_bytes[key[0]] -= entry[1]
        return True

    def _evict_locked(self, space: str | None) -> list[Entry]:
        """Least recently used first: past the space's cap within ``space``, then past the
        global cap anywhere; the entry just written (the newest) always stays."""
        evicted: list[Entry] = []
        if space is not None and self.max_space_bytes is not None:
            for key in [k for k in self._entries if k[0] == space][:-1]:
                if self._space_bytes[space] <= self.max_space_bytes:
                    break
                self._drop_locked(key)
                evicted.append(key)
        while self._bytes > self.max_bytes and len(self._entries) > 1:
            key = next(iter(self._entries))
            self._drop_locked(key)
            evicted.append(key)
        return evicted

    def _scan(self) -> None:
        """Index what a previous run left, oldest first by modification time; drop debris."""
        found: list[tuple[float, Entry, MeshInfo, int]] = []
        folders = [self.directory, *(p for p in self.directory.iterdir() if p.is_dir() and p.name.startswith("k-"))]
        for folder in folders:
            space = "" if folder == self.directory else folder.name
            for path in folder.iterdir():
                if path.name.endswith(".tmp"):
                    path.unlink(missing_ok=True)
                    continue
                if path.suffix == ".prep" and not path.with_suffix(".json").exists():
                    path.unlink(missing_ok=True)  # its entry was deleted or evicted while a worker wrote it
                    continue
                if path.suffix != ".json":
                    continue
                try:
                    info = MeshInfo.model_validate_json(path.read_bytes())
                    size = self._mesh_path((space, info.id)).stat().st_size + path.stat().st_size
                except (OSError, ValueError):
                    log.warning("mesh store: ignoring unreadable entry %s", path.name)
                    continue
                found.append((path.stat().st_mtime, (space, info.id), info, size))
        for _, key, info, size in sorted(found, key=lambda t: t[0]):
            self._add_locked(key, info, size)
            self._count_prepared(key)
        evicted = self._evict_locked(None)  # the caps may have shrunk since
        for space in list(self._space_bytes):
            evicted += self._evict_locked(space)
        for key in evicted:
            self._unlink(key)

    def _unlink(self, key: Entry) -> None:
        self._meta_path(key).unlink(missing_ok=True)
        self._mesh_path(key).unlink(missing_ok=True)
        self._prepared_path(key).unlink(missing_ok=True)

    def _prepared_path(self, key: Entry) -> Path:
        return prepared_path(self.directory, key)

    def _mesh_path(self, key: Entry) -> Path:
        return self.directory / key[0] / f"{key[1]}.mesh"

    def _meta_path(self, key: Entry) -> Path:
        return self.directory / key[0] / f"{key[1]}.json"


def prepared_path(directory: Path, key: Entry) -> Path:
    """Where the ``.prep`` of entry ``key`` lives in the store at ``directory``."""
    return directory / key[0] / f"{key[1]}.prep"


class DiskPrepared:
    """A worker's access to the ``.prep`` files of the disk store at ``directory``: no index,
    no accounting (the API process's :class:`DiskMeshStore` counts them on use)."""

    def __init__(self, directory: Path) -> None:
        self.directory = directory

    def read(self, mesh_id: str, *, space: str | None = None) -> bytes:
        """The entry's mesh file; raises :class:`NotFound` when it is not there."""
        try:
            return (self.directory / space_dir(space) / f"{mesh_id}.mesh").read_bytes()
        except FileNotFoundError as exc:
            raise NotFound(f"mesh {mesh_id!r} left the store (evicted or deleted) before a worker "
                           "could read it; upload it again") from exc

    def read_prepared(self, mesh_id: str, *, space: str | None = None) -> mmap.mmap | None:
        """The entry's ``.prep`` mapped read-only (shared with every worker reading it), or
        None. Writers only ever rename a whole file into place, so a mapping never changes."""
        try:
            with prepared_path(self.directory, (space_dir(space), mesh_id)).open("rb") as f:
                if os.fstat(f.fileno()).st_size == 0:  # mmap cannot map an empty file
                    return None
                return mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
        except FileNotFoundError:
            return None

    def write_prepared(self, mesh_id: str, chunks: Iterable[Chunk], *, space: str | None = None,
                       must_exist: bool = True) -> bool:
        """Write the entry's ``.prep`` atomically; with ``must_exist`` only if the mesh entry
        is there (a render's lazy write), without (an upload, whose entry comes next)."""
        key = (space_dir(space), mesh_id)
        if must_exist and not (self.directory / key[0] / f"{mesh_id}.json").exists():
            return False
        (self.directory / key[0]).mkdir(parents=True, exist_ok=True)
        write_atomic(prepared_path(self.directory, key), chunks)
        return True

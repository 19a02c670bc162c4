"""The embedded mesh store: one local directory, least recently used evicted past a byte cap.

Layout of a :class:`DiskMeshStore` directory::

    <id>.mesh   the uploaded bytes
    <id>.json   its MeshInfo; written last, so its presence means the entry is complete

Both are written to a temporary file in the same directory and renamed into place, so two
concurrent uploads of the same mesh (same id, same bytes) cannot leave a torn file.
"""

from __future__ import annotations

import logging
import os
import tempfile
import threading
from collections import OrderedDict
from pathlib import Path

from api_schemas.meshes import MeshInfo
from renderer.errors import LimitExceeded
from service.errors import NotFound

log = logging.getLogger("inkmesh.store")


class DiskMeshStore:
    """A directory of meshes holding at most ``max_bytes`` (files and stats together)."""

    def __init__(self, directory: Path, *, max_bytes: int) -> None:
        self.directory = directory
        self.max_bytes = max_bytes
        self._lock = threading.Lock()
        self._entries: OrderedDict[str, tuple[MeshInfo, int]] = OrderedDict()  # oldest first
        self._bytes = 0
        directory.mkdir(parents=True, exist_ok=True)
        self._scan()

    @property
    def total_bytes(self) -> int:
        return self._bytes

    def get(self, mesh_id: str) -> MeshInfo | None:
        with self._lock:
            entry = self._entries.get(mesh_id)
            if entry is None:
                return None
            self._entries.move_to_end(mesh_id)
            return entry[0]

    def read(self, mesh_id: str) -> bytes:
        if self.get(mesh_id) is None:
            raise NotFound(f"no mesh with id {mesh_id!r}; upload it with POST /v1/meshes")
        try:
            return self._mesh_path(mesh_id).read_bytes()
        except FileNotFoundError as exc:  # evicted or deleted between get and read
            raise NotFound(f"mesh {mesh_id!r} was just evicted from the store; upload it again") from exc

    def put(self, info: MeshInfo, data: bytes) -> None:
        meta = info.model_dump_json().encode()
        size = len(data) + len(meta)
        if size > self.max_bytes:
            raise LimitExceeded(
                f"mesh is {len(data):,} bytes; the mesh store holds at most {self.max_bytes:,} bytes"
            )
        self._write(self._mesh_path(info.id), data)
        self._write(self._meta_path(info.id), meta)
        with self._lock:
            old = self._entries.pop(info.id, None)
            if old is not None:
                self._bytes -= old[1]
            self._entries[info.id] = (info, size)
            self._bytes += size
            evicted = self._evict_locked()
        for mesh_id in evicted:
            self._unlink(mesh_id)
            log.info("mesh store full: evicted %s", mesh_id)

    def delete(self, mesh_id: str) -> bool:
        with self._lock:
            entry = self._entries.pop(mesh_id, None)
            if entry is not None:
                self._bytes -= entry[1]
        if entry is None:
            return False
        self._unlink(mesh_id)
        return True

    def close(self) -> None:
        """Nothing to release: every call opens and closes its own files."""

    def _evict_locked(self) -> list[str]:
        evicted: list[str] = []
        while self._bytes > self.max_bytes and len(self._entries) > 1:
            mesh_id, (_, size) = self._entries.popitem(last=False)
            self._bytes -= size
            evicted.append(mesh_id)
        return evicted

    def _scan(self) -> None:
        """Index what a previous run left, oldest first by modification time; drop debris."""
        found: list[tuple[float, MeshInfo, int]] = []
        for path in self.directory.iterdir():
            if path.name.endswith(".tmp"):
                path.unlink(missing_ok=True)
                continue
            if path.suffix != ".json":
                continue
            try:
                info = MeshInfo.model_validate_json(path.read_bytes())
                size = self._mesh_path(info.id).stat().st_size + path.stat().st_size
            except (OSError, ValueError):
                log.warning("mesh store: ignoring unreadable entry %s", path.name)
                continue
            found.append((path.stat().st_mtime, info, size))
        for _, info, size in sorted(found, key=lambda t: t[0]):
            self._entries[info.id] = (info, size)
            self._bytes += size
        for mesh_id in self._evict_locked():  # the cap may have shrunk since
            self._unlink(mesh_id)

    def _write(self, path: Path, data: bytes) -> None:
        fd, tmp = tempfile.mkstemp(dir=self.directory, prefix="." + path.name + ".", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise

    def _unlink(self, mesh_id: str) -> None:
        self._meta_path(mesh_id).unlink(missing_ok=True)
        self._mesh_path(mesh_id).unlink(missing_ok=True)

    def _mesh_path(self, mesh_id: str) -> Path:
        return self.directory / f"{mesh_id}.mesh"

    def _meta_path(self, mesh_id: str) -> Path:
        return self.directory / f"{mesh_id}.json"

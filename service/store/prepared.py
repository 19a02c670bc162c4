"""Prepared meshes shared through the mesh store, as a worker sees them.

A worker that does not hold a mesh (a respawned worker, another replica) reads the mesh's
prepared entry from the store (:mod:`renderer.prepared_io`: the parsed arrays and features,
versioned and checksummed) instead of parsing the file and computing the features again.
The entry lives inside the mesh's own store entry, so it is bounded, evicted, expired and
deleted with it:

- the upload's worker writes it right after parsing, before it replies, so the store
  counts it when the upload's route stores the mesh;
- a worker that had to parse a stored mesh anyway (no entry yet, an entry evicted from a
  full store, or one it rejected) writes it after it has sent its reply, only while the
  mesh's entry still exists;
- an entry that does not verify (another format version or field schema, a checksum
  mismatch, truncated, another mesh's) is logged and ignored, never served: the worker
  parses the mesh and writes a new entry over it.

With sharing on, a render by id carries no mesh bytes: a worker that must parse reads the
file from the store itself (:meth:`SharedMeshes.read_mesh`), so the API process neither reads
it nor pipes it to a worker that will not need it.

The prepared entry is a cache: any failure reading or writing it is logged and the worker
parses, as it did before this existed.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from renderer import prepared_io
from renderer.prepared import PreparedMesh
from service.files import Chunk

log = logging.getLogger("inkmesh.store")


@dataclass(frozen=True)
class SharedPrepared:
    """Where a worker finds the store (plain data, pickled across ``spawn``)."""

    mesh_store: str  # Settings.mesh_store: "disk" or a Redis URL
    store_dir: Path
    ttl_s: int
    max_space_bytes: int | None


class PreparedBackend(Protocol):
    def read(self, mesh_id: str, *, space: str | None = None) -> bytes: ...

    def read_prepared(self, mesh_id: str, *, space: str | None = None) -> prepared_io.Buffer | None: ...

    def write_prepared(self, mesh_id: str, chunks: list[Chunk], *, space: str | None = None,
                       must_exist: bool = True) -> bool: ...


class SharedMeshes:
    """One worker's reader and writer of prepared entries."""

    def __init__(self, config: SharedPrepared) -> None:
        self.backend = open_backend(config)

    def load(self, mesh_id: str, space: str | None) -> PreparedMesh | None:
        """The verified prepared mesh of ``mesh_id``, or None (absent, rejected, or the
        store failed: each logged but absence): the caller parses the mesh then."""
        started = time.perf_counter()
        try:
            buffer = self.backend.read_prepared(mesh_id, space=space)
        except Exception as exc:  # a cache: the worker parses instead
            log.warning("prepared mesh %s: store read failed (%s: %s); parsing the mesh", mesh_id,
                        type(exc).__name__, exc)
            return None
        if buffer is None:
            return None
        try:
            prepared = prepared_io.decode(buffer, key=mesh_id)
        except prepared_io.EntryRejected as exc:
            log.warning("prepared mesh %s: %s entry ignored (%s); parsing the mesh and writing it again",
                        mesh_id, exc.reason, exc)
            return None
        log.info("prepared mesh %s: loaded from the store in %.1f ms", mesh_id,
                 (time.perf_counter() - started) * 1000)
        return prepared

    def read_mesh(self, mesh_id: str, space: str | None) -> bytes:
        """The stored mesh file, for a worker that must parse it; raises
        :class:`~service.errors.NotFound` when the entry left the store."""
        return self.backend.read(mesh_id, space=space)

    def save(self, prepared: PreparedMesh, space: str | None, *, must_exist: bool) -> None:
        """Write ``prepared``'s entry (see the module docstring for ``must_exist``)."""
        mesh_id = prepared.mesh.content_hash
        started = time.perf_counter()
        try:
            chunks = prepared_io.encode(prepared)
            written = self.backend.write_prepared(mesh_id, list(chunks), space=space, must_exist=must_exist)
        except Exception as exc:  # a cache: rendering goes on without it
            log.warning("prepared mesh %s: store write failed (%s: %s)", mesh_id, type(exc).__name__, exc)
            return
        if written:
            log.info("prepared mesh %s: %s bytes written to the store in %.1f ms", mesh_id,
                     f"{prepared_io.encoded_size(chunks):,}", (time.perf_counter() - started) * 1000)
        else:
            log.info("prepared mesh %s: not written, its entry left the store meanwhile", mesh_id)


def open_backend(config: SharedPrepared) -> PreparedBackend:
    """The disk store's folder (no index: the API process keeps that) or a Redis client."""
    if config.mesh_store == "disk":
        from service.store.disk import DiskPrepared

        return DiskPrepared(config.store_dir)
    from service.store.redis import RedisMeshStore  # only deployments that use Redis import it

    return RedisMeshStore(config.mesh_store, ttl_s=config.ttl_s, retry_after_s=1,
                          max_space_bytes=config.max_space_bytes, check_policy=False)

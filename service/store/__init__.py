"""Mesh stores: uploaded mesh files and their stats, by id, bounded.

:class:`MeshStore` is the interface the routes use; :func:`open_store` picks one from the
settings:

- ``disk`` (:mod:`service.store.disk`): the embedded default, one local directory;
- ``redis://...`` (:mod:`service.store.redis`): one Redis shared by several replicas.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Protocol

from api_schemas.meshes import MeshInfo
from renderer.prepared_io import Buffer
from service.files import Chunk
from service.settings import Settings
from service.store.disk import DiskMeshStore
from service.store.prepared import SharedPrepared


class MeshStore(Protocol):
    """Every method takes the mesh space: None (no API keys: one shared space) or the name
    of the API key whose private space it is (:mod:`service.store.spaces`)."""

    def get(self, mesh_id: str, *, space: str | None = None) -> MeshInfo | None:
        """The entry's info (marking it recently used), or None."""
        ...

    def read(self, mesh_id: str, *, space: str | None = None) -> bytes:
        """The mesh file's bytes; raises :class:`~service.errors.NotFound`."""
        ...

    def put(self, info: MeshInfo, data: bytes, *, space: str | None = None) -> None:
        """Store ``data`` under ``info.id``, evicting old entries past the caps."""
        ...

    def stage(self, *, space: str | None = None) -> Path:
        """A new empty local temporary file for an upload to stream into, then
        :meth:`put_file`; the caller deletes it when it does not get that far."""
        ...

    def put_file(self, info: MeshInfo, path: Path, *, space: str | None = None) -> None:
        """Store the file at ``path`` (from :meth:`stage`; consumed) under ``info.id``, with
        the prepared mesh a worker wrote for it, evicting old entries past the caps."""
        ...

    def read_prepared(self, mesh_id: str, *, space: str | None = None) -> Buffer | None:
        """The entry's prepared mesh (:mod:`renderer.prepared_io`), unverified, or None."""
        ...

    def write_prepared(self, mesh_id: str, chunks: Iterable[Chunk], *, space: str | None = None,
                       must_exist: bool = True) -> bool:
        """Store the entry's prepared mesh (:mod:`service.store.prepared` says when)."""
        ...

    def delete(self, mesh_id: str, *, space: str | None = None) -> bool:
        """Remove the entry; False if there was none."""
        ...

    def close(self) -> None:
        """Release connections (the app's lifespan calls it at shutdown)."""
        ...

    @property
    def total_bytes(self) -> int:
        """Bytes the store holds now (it feeds a metric: never raises)."""
        ...


def open_store(settings: Settings) -> MeshStore:
    """The store ``INKMESH_MESH_STORE`` names: the disk directory, or a shared Redis."""
    if settings.mesh_store == "disk":
        return DiskMeshStore(settings.store_dir, max_bytes=settings.store_max_bytes,
                             max_space_bytes=settings.store_key_max_bytes)
    from service.store.redis import RedisMeshStore  # only deployments that use Redis import it

    return RedisMeshStore(settings.mesh_store, ttl_s=settings.mesh_store_ttl_s,
                          retry_after_s=settings.retry_after_s, max_space_bytes=settings.store_key_max_bytes,
                          staging_dir=settings.store_dir / "staging")


def shared_prepared(settings: Settings) -> SharedPrepared | None:
    """What workers need to share prepared meshes through the store; None when
    ``INKMESH_STORE_PREPARED`` is off."""
    if not settings.store_prepared:
        return None
    return SharedPrepared(settings.mesh_store, settings.store_dir, settings.mesh_store_ttl_s,
                          settings.store_key_max_bytes)

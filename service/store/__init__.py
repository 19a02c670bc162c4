"""Mesh stores: uploaded mesh files and their stats, by id, bounded.

:class:`MeshStore` is the interface the routes use; :func:`open_store` picks one from the
settings:

- ``disk`` (:mod:`service.store.disk`): the embedded default, one local directory;
- ``redis://...`` (:mod:`service.store.redis`): one Redis shared by several replicas.
"""

from __future__ import annotations

from typing import Protocol

from api_schemas.meshes import MeshInfo
from service.settings import Settings
from service.store.disk import DiskMeshStore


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
                          retry_after_s=settings.retry_after_s, max_space_bytes=settings.store_key_max_bytes)

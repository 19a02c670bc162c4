"""Store entries for the store tests: ``info(n, size)`` is the n-th distinct MeshInfo."""

from __future__ import annotations

from api_schemas.meshes import MeshInfo


def info(n: int, size: int) -> MeshInfo:
    return MeshInfo(id=f"{n:064x}", format="obj", bytes=size, vertices=3, faces=1,
                    bounds=[[0, 0, 0], [1, 1, 0]], boundary_edges=3, non_manifold_edges=0,
                    crease_edges=0, watertight=False)

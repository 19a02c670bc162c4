"""Response bodies of ``/v1/meshes``: what a worker found in a mesh, and a stored entry."""

from __future__ import annotations

from pydantic import Field

from api_schemas.base import ResponseBody


class MeshStats(ResponseBody):
    """What a worker found when it parsed a mesh (after merging vertices by position)."""

    vertices: int = Field(description="Unique vertex positions.")
    faces: int = Field(description="Triangles, degenerate ones dropped.")
    bounds: list[list[float]] = Field(description="[[min x, y, z], [max x, y, z]], mesh units.")
    boundary_edges: int = Field(description="Edges with one face.")
    non_manifold_edges: int = Field(description="Edges with more than two faces.")
    crease_edges: int = Field(description="Manifold edges sharper than the default crease angle (60°).")
    watertight: bool = Field(description="No boundary and no non-manifold edge.")


class MeshInfo(MeshStats):
    """A stored mesh: its id (the content hash) and its stats."""

    id: str = Field(description="sha256 hex of the format name and the file bytes.",
                    pattern="^[0-9a-f]{64}$")
    format: str = Field(description="Mesh format, from the file name (or the `format` field).")
    bytes: int = Field(description="Size of the uploaded file.")

"""Response bodies of ``/v1/meshes``: what a worker found in a mesh, and a stored entry."""

from __future__ import annotations

from pydantic import Field

from api_schemas.base import ResponseBody


class MaterialSummary(ResponseBody):
    name: str = Field(description="As in the file (`material <index>` when it has none).")
    base_color: str = Field(description="Base color factor as #rrggbb (alpha left out).")
    textured: bool = Field(description="Has a base color texture that could be read.")


class Materials(ResponseBody):
    count: int = Field(0, description="Materials used by at least one face.")
    items: list[MaterialSummary] = Field(default_factory=list)


class PartSummary(ResponseBody):
    name: str = Field(description="glTF node, OBJ object/group, 3MF object; `mesh` for formats without names.")
    faces: int = Field(description="Triangles of this part.")


class Textures(ResponseBody):
    count: int = Field(0, description="Distinct base color textures.")
    sizes: list[list[int]] = Field(default_factory=list, description="[width, height] of each, pixels.")


class MeshStats(ResponseBody):
    """What a worker found when it parsed a mesh (after merging vertices by position)."""

    vertices: int = Field(description="Unique vertex positions.")
    faces: int = Field(description="Triangles, degenerate ones dropped.")
    bounds: list[list[float]] = Field(description="[[min x, y, z], [max x, y, z]], mesh units.")
    boundary_edges: int = Field(description="Edges with one face.")
    non_manifold_edges: int = Field(description="Edges with more than two faces.")
    crease_edges: int = Field(description="Manifold edges sharper than the default crease angle (60°).")
    watertight: bool = Field(description="No boundary and no non-manifold edge.")
    material_boundary_edges: int = Field(0, description="Manifold edges between two materials or parts.")
    materials: Materials = Field(default_factory=Materials, description="The asset's materials.")
    parts: list[PartSummary] = Field(default_factory=list, description="Named parts with their face counts.")
    vertex_colors: bool = Field(False, description="The asset has vertex colors.")
    textures: Textures = Field(default_factory=Textures, description="Base color textures.")
    warnings: list[str] = Field(default_factory=list, description="What was read differently than written "
                                "(a texture missing from the upload, ...), each saying what was done instead.")


class MeshInfo(MeshStats):
    """A stored mesh: its id (the content hash) and its stats."""

    id: str = Field(description="sha256 hex of the format name and the file bytes.",
                    pattern="^[0-9a-f]{64}$")
    format: str = Field(description="Mesh format, from the file name (or the `format` field); `zip` for an archive.")
    model: str | None = Field(None, description="The model file chosen in a .zip upload (the `model` field).")
    bytes: int = Field(description="Size of the uploaded file.")

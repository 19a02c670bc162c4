from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.materials import Materials
    from ..models.part_summary import PartSummary
    from ..models.textures import Textures


T = TypeVar("T", bound="MeshInfo")


@_attrs_define
class MeshInfo:
    """A stored mesh: its id (the content hash) and its stats.

    Attributes:
        vertices (int): Unique vertex positions.
        faces (int): Triangles, degenerate ones dropped.
        bounds (list[list[float]]): [[min x, y, z], [max x, y, z]], mesh units.
        boundary_edges (int): Edges with one face.
        non_manifold_edges (int): Edges with more than two faces.
        crease_edges (int): Manifold edges sharper than the default crease angle (60°).
        watertight (bool): No boundary and no non-manifold edge.
        id (str): sha256 hex of the format name and the file bytes.
        format_ (str): Mesh format, from the file name (or the `format` field); `zip` for an archive.
        bytes_ (int): Size of the uploaded file.
        material_boundary_edges (int | Unset): Manifold edges between two materials or parts. Default: 0.
        materials (Materials | Unset):
        parts (list[PartSummary] | Unset): Named parts with their face counts.
        vertex_colors (bool | Unset): The asset has vertex colors. Default: False.
        textures (Textures | Unset):
        warnings (list[str] | Unset): What was read differently than written (a texture missing from the upload, ...),
            each saying what was done instead.
        model (None | str | Unset): The model file chosen in a .zip upload (the `model` field).
    """

    vertices: int
    faces: int
    bounds: list[list[float]]
    boundary_edges: int
    non_manifold_edges: int
    crease_edges: int
    watertight: bool
    id: str
    format_: str
    bytes_: int
    material_boundary_edges: int | Unset = 0
    materials: Materials | Unset = UNSET
    parts: list[PartSummary] | Unset = UNSET
    vertex_colors: bool | Unset = False
    textures: Textures | Unset = UNSET
    warnings: list[str] | Unset = UNSET
    model: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        vertices = self.vertices

        faces = self.faces

        bounds = []
        for bounds_item_data in self.bounds:
            bounds_item = bounds_item_data

            bounds.append(bounds_item)

        boundary_edges = self.boundary_edges

        non_manifold_edges = self.non_manifold_edges

        crease_edges = self.crease_edges

        watertight = self.watertight

        id = self.id

        format_ = self.format_

        bytes_ = self.bytes_

        material_boundary_edges = self.material_boundary_edges

        materials: dict[str, Any] | Unset = UNSET
        if not isinstance(self.materials, Unset):
            materials = self.materials.to_dict()

        parts: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.parts, Unset):
            parts = []
            for parts_item_data in self.parts:
                parts_item = parts_item_data.to_dict()
                parts.append(parts_item)

        vertex_colors = self.vertex_colors

        textures: dict[str, Any] | Unset = UNSET
        if not isinstance(self.textures, Unset):
            textures = self.textures.to_dict()

        warnings: list[str] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = self.warnings

        model: None | str | Unset
        if isinstance(self.model, Unset):
            model = UNSET
        else:
            model = self.model

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "vertices": vertices,
                "faces": faces,
                "bounds": bounds,
                "boundary_edges": boundary_edges,
                "non_manifold_edges": non_manifold_edges,
                "crease_edges": crease_edges,
                "watertight": watertight,
                "id": id,
                "format": format_,
                "bytes": bytes_,
            }
        )
        if material_boundary_edges is not UNSET:
            field_dict["material_boundary_edges"] = material_boundary_edges
        if materials is not UNSET:
            field_dict["materials"] = materials
        if parts is not UNSET:
            field_dict["parts"] = parts
        if vertex_colors is not UNSET:
            field_dict["vertex_colors"] = vertex_colors
        if textures is not UNSET:
            field_dict["textures"] = textures
        if warnings is not UNSET:
            field_dict["warnings"] = warnings
        if model is not UNSET:
            field_dict["model"] = model

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.materials import Materials
        from ..models.part_summary import PartSummary
        from ..models.textures import Textures

        d = dict(src_dict)
        vertices = d.pop("vertices")

        faces = d.pop("faces")

        bounds = []
        _bounds = d.pop("bounds")
        for bounds_item_data in _bounds:
            bounds_item = cast(list[float], bounds_item_data)

            bounds.append(bounds_item)

        boundary_edges = d.pop("boundary_edges")

        non_manifold_edges = d.pop("non_manifold_edges")

        crease_edges = d.pop("crease_edges")

        watertight = d.pop("watertight")

        id = d.pop("id")

        format_ = d.pop("format")

        bytes_ = d.pop("bytes")

        material_boundary_edges = d.pop("material_boundary_edges", UNSET)

        _materials = d.pop("materials", UNSET)
        materials: Materials | Unset
        if isinstance(_materials, Unset):
            materials = UNSET
        else:
            materials = Materials.from_dict(_materials)

        _parts = d.pop("parts", UNSET)
        parts: list[PartSummary] | Unset = UNSET
        if _parts is not UNSET:
            parts = []
            for parts_item_data in _parts:
                parts_item = PartSummary.from_dict(parts_item_data)

                parts.append(parts_item)

        vertex_colors = d.pop("vertex_colors", UNSET)

        _textures = d.pop("textures", UNSET)
        textures: Textures | Unset
        if isinstance(_textures, Unset):
            textures = UNSET
        else:
            textures = Textures.from_dict(_textures)

        warnings = cast(list[str], d.pop("warnings", UNSET))

        def _parse_model(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        model = _parse_model(d.pop("model", UNSET))

        mesh_info = cls(
            vertices=vertices,
            faces=faces,
            bounds=bounds,
            boundary_edges=boundary_edges,
            non_manifold_edges=non_manifold_edges,
            crease_edges=crease_edges,
            watertight=watertight,
            id=id,
            format_=format_,
            bytes_=bytes_,
            material_boundary_edges=material_boundary_edges,
            materials=materials,
            parts=parts,
            vertex_colors=vertex_colors,
            textures=textures,
            warnings=warnings,
            model=model,
        )

        return mesh_info

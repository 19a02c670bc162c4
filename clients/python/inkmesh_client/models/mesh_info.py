from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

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
        format_ (str): Mesh format, from the file name (or the `format` field).
        bytes_ (int): Size of the uploaded file.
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

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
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
        )

        return mesh_info

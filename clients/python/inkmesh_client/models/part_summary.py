from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="PartSummary")


@_attrs_define
class PartSummary:
    """
    Attributes:
        name (str): glTF node, OBJ object/group, 3MF object; `mesh` for formats without names.
        faces (int): Triangles of this part.
    """

    name: str
    faces: int

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        faces = self.faces

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "faces": faces,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        name = d.pop("name")

        faces = d.pop("faces")

        part_summary = cls(
            name=name,
            faces=faces,
        )

        return part_summary

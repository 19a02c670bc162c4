from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="MaterialSummary")


@_attrs_define
class MaterialSummary:
    """
    Attributes:
        name (str): As in the file (`material <index>` when it has none).
        base_color (str): Base color factor as #rrggbb (alpha left out).
        textured (bool): Has a base color texture that could be read.
    """

    name: str
    base_color: str
    textured: bool

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        base_color = self.base_color

        textured = self.textured

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "base_color": base_color,
                "textured": textured,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        name = d.pop("name")

        base_color = d.pop("base_color")

        textured = d.pop("textured")

        material_summary = cls(
            name=name,
            base_color=base_color,
            textured=textured,
        )

        return material_summary

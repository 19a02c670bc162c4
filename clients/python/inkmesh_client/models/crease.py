from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Crease")


@_attrs_define
class Crease:
    """
    Attributes:
        enabled (bool | Unset): Draw this line type. Default: True.
        width (float | Unset): Line width in output pixels. Default: 1.5.
        color (str | Unset): Line color (CSS hex; #rrggbbaa for translucent). Default: '#000000'.
        angle (float | Unset): Edges whose two face normals differ by more than this angle (0° = flat; Blender's 'crease
            angle' is 180° minus this). Default: 60.0.
    """

    enabled: bool | Unset = True
    width: float | Unset = 1.5
    color: str | Unset = "#000000"
    angle: float | Unset = 60.0

    def to_dict(self) -> dict[str, Any]:
        enabled = self.enabled

        width = self.width

        color = self.color

        angle = self.angle

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if enabled is not UNSET:
            field_dict["enabled"] = enabled
        if width is not UNSET:
            field_dict["width"] = width
        if color is not UNSET:
            field_dict["color"] = color
        if angle is not UNSET:
            field_dict["angle"] = angle

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        enabled = d.pop("enabled", UNSET)

        width = d.pop("width", UNSET)

        color = d.pop("color", UNSET)

        angle = d.pop("angle", UNSET)

        crease = cls(
            enabled=enabled,
            width=width,
            color=color,
            angle=angle,
        )

        return crease

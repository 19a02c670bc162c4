from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="LightContour")


@_attrs_define
class LightContour:
    """The shadow terminator: where n·l = 0, interpolated across faces from the smooth vertex
    normals like the ``smooth`` silhouette, for the request's ``light``.

        Attributes:
            enabled (bool | Unset):  Default: False.
            width (float | Unset): Line width in output pixels. Default: 1.5.
            color (str | Unset): Line color (CSS hex; #rrggbbaa for translucent). Default: '#000000'.
    """

    enabled: bool | Unset = False
    width: float | Unset = 1.5
    color: str | Unset = "#000000"

    def to_dict(self) -> dict[str, Any]:
        enabled = self.enabled

        width = self.width

        color = self.color

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if enabled is not UNSET:
            field_dict["enabled"] = enabled
        if width is not UNSET:
            field_dict["width"] = width
        if color is not UNSET:
            field_dict["color"] = color

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        enabled = d.pop("enabled", UNSET)

        width = d.pop("width", UNSET)

        color = d.pop("color", UNSET)

        light_contour = cls(
            enabled=enabled,
            width=width,
            color=color,
        )

        return light_contour

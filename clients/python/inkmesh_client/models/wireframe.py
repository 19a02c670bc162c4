from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.wireframe_method import WireframeMethod, check_wireframe_method
from ..types import UNSET, Unset

T = TypeVar("T", bound="Wireframe")


@_attrs_define
class Wireframe:
    """
    Attributes:
        enabled (bool | Unset):  Default: False.
        width (float | Unset): Width in pixels of the output image. Default: 1.0.
        color (str | Unset): Line color (CSS hex; #rrggbbaa for translucent). Default: '#000000'.
        method (WireframeMethod | Unset): How lines win the z conflict with the fill: `polygon_offset` (two passes),
            `stencil` (exact, per polygon, slow), `texture` (1D line texture, one pass). Default: 'polygon_offset'.
    """

    enabled: bool | Unset = False
    width: float | Unset = 1.0
    color: str | Unset = "#000000"
    method: WireframeMethod | Unset = "polygon_offset"

    def to_dict(self) -> dict[str, Any]:
        enabled = self.enabled

        width = self.width

        color = self.color

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if enabled is not UNSET:
            field_dict["enabled"] = enabled
        if width is not UNSET:
            field_dict["width"] = width
        if color is not UNSET:
            field_dict["color"] = color
        if method is not UNSET:
            field_dict["method"] = method

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        enabled = d.pop("enabled", UNSET)

        width = d.pop("width", UNSET)

        color = d.pop("color", UNSET)

        _method = d.pop("method", UNSET)
        method: WireframeMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = check_wireframe_method(_method)

        wireframe = cls(
            enabled=enabled,
            width=width,
            color=color,
            method=method,
        )

        return wireframe

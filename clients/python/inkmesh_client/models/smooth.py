from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Smooth")


@_attrs_define
class Smooth:
    """The zero set of n·v interpolated across each face from the smooth vertex normals
    (Hertzmann & Zorin 2000): one segment per face crossing it, chained; no zig-zag along
    mesh edges on scanned surfaces. Hard-edged (CAD) meshes have averaged normals at their
    creases: use ``object_space`` there.

        Attributes:
            method (Literal['smooth']):  Default: 'smooth'.
            enabled (bool | Unset): Draw this line type. Default: True.
            width (float | Unset): Width in pixels of the output image. Default: 2.5.
            color (str | Unset): Line color (CSS hex; #rrggbbaa for translucent). Default: '#000000'.
    """

    method: Literal["smooth"] = "smooth"
    enabled: bool | Unset = True
    width: float | Unset = 2.5
    color: str | Unset = "#000000"

    def to_dict(self) -> dict[str, Any]:
        method = self.method

        enabled = self.enabled

        width = self.width

        color = self.color

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "method": method,
            }
        )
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
        method = cast(Literal["smooth"], d.pop("method"))
        if method != "smooth":
            raise ValueError(f"method must match const 'smooth', got '{method}'")

        enabled = d.pop("enabled", UNSET)

        width = d.pop("width", UNSET)

        color = d.pop("color", UNSET)

        smooth = cls(
            method=method,
            enabled=enabled,
            width=width,
            color=color,
        )

        return smooth

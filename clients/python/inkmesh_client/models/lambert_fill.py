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

T = TypeVar("T", bound="LambertFill")


@_attrs_define
class LambertFill:
    """color × max(n·l, 0) + color × ambient.

    Attributes:
        mode (Literal['lambert']):  Default: 'lambert'.
        color (str | Unset): Surface color (CSS hex). Default: '#d0d0d0'.
        ambient (float | Unset): Fraction of the color on unlit parts. Default: 0.15.
    """

    mode: Literal["lambert"] = "lambert"
    color: str | Unset = "#d0d0d0"
    ambient: float | Unset = 0.15

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        color = self.color

        ambient = self.ambient

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mode": mode,
            }
        )
        if color is not UNSET:
            field_dict["color"] = color
        if ambient is not UNSET:
            field_dict["ambient"] = ambient

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        mode = cast(Literal["lambert"], d.pop("mode"))
        if mode != "lambert":
            raise ValueError(f"mode must match const 'lambert', got '{mode}'")

        color = d.pop("color", UNSET)

        ambient = d.pop("ambient", UNSET)

        lambert_fill = cls(
            mode=mode,
            color=color,
            ambient=ambient,
        )

        return lambert_fill

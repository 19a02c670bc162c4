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

T = TypeVar("T", bound="FlatFill")


@_attrs_define
class FlatFill:
    """The base color, unlit: exactly this color on every pixel of the object.

    Attributes:
        mode (Literal['flat']):  Default: 'flat'.
        color (str | Unset): Surface color (CSS hex). Default: '#d0d0d0'.
    """

    mode: Literal["flat"] = "flat"
    color: str | Unset = "#d0d0d0"

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        color = self.color

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mode": mode,
            }
        )
        if color is not UNSET:
            field_dict["color"] = color

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        mode = cast(Literal["flat"], d.pop("mode"))
        if mode != "flat":
            raise ValueError(f"mode must match const 'flat', got '{mode}'")

        color = d.pop("color", UNSET)

        flat_fill = cls(
            mode=mode,
            color=color,
        )

        return flat_fill

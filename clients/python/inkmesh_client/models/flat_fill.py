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

from ..models.flat_fill_source import FlatFillSource, check_flat_fill_source
from ..types import UNSET, Unset

T = TypeVar("T", bound="FlatFill")


@_attrs_define
class FlatFill:
    """The base color, unlit: exactly this color on every pixel of the object.

    Attributes:
        mode (Literal['flat']):  Default: 'flat'.
        color (str | Unset): Surface color (CSS hex). Default: '#d0d0d0'.
        source (FlatFillSource | Unset): Where the surface color comes from. `auto`: the asset's own colors (material
            base colors x textures x vertex colors) when the mesh has any, else this fill's color; `asset`: always the
            asset's (white where it has none); `uniform`: always this fill's color. Default: 'auto'.
    """

    mode: Literal["flat"] = "flat"
    color: str | Unset = "#d0d0d0"
    source: FlatFillSource | Unset = "auto"

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        color = self.color

        source: str | Unset = UNSET
        if not isinstance(self.source, Unset):
            source = self.source

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mode": mode,
            }
        )
        if color is not UNSET:
            field_dict["color"] = color
        if source is not UNSET:
            field_dict["source"] = source

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        mode = cast(Literal["flat"], d.pop("mode"))
        if mode != "flat":
            raise ValueError(f"mode must match const 'flat', got '{mode}'")

        color = d.pop("color", UNSET)

        _source = d.pop("source", UNSET)
        source: FlatFillSource | Unset
        if isinstance(_source, Unset):
            source = UNSET
        else:
            source = check_flat_fill_source(_source)

        flat_fill = cls(
            mode=mode,
            color=color,
            source=source,
        )

        return flat_fill

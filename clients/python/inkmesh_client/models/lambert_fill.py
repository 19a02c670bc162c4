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

from ..models.lambert_fill_source import LambertFillSource, check_lambert_fill_source
from ..types import UNSET, Unset

T = TypeVar("T", bound="LambertFill")


@_attrs_define
class LambertFill:
    """color × max(n·l, 0) + color × ambient.

    Attributes:
        mode (Literal['lambert']):  Default: 'lambert'.
        color (str | Unset): Surface color (CSS hex). Default: '#d0d0d0'.
        source (LambertFillSource | Unset): Where the surface color comes from. `auto`: the asset's own colors (material
            base colors x textures x vertex colors) when the mesh has any, else this fill's color; `asset`: always the
            asset's (white where it has none); `uniform`: always this fill's color. Default: 'auto'.
        smoothing (int | Unset): Shading-normal smoothing: steps of area-weighted normal diffusion over each vertex's
            one-ring (computed once per mesh and level), so the tones of a scanned surface follow its shape, not every bump
            of the scan. 0 = off. Lines stay on the true geometry. Default: 0.
        ambient (float | Unset): Fraction of the color on unlit parts. Default: 0.15.
    """

    mode: Literal["lambert"] = "lambert"
    color: str | Unset = "#d0d0d0"
    source: LambertFillSource | Unset = "auto"
    smoothing: int | Unset = 0
    ambient: float | Unset = 0.15

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        color = self.color

        source: str | Unset = UNSET
        if not isinstance(self.source, Unset):
            source = self.source

        smoothing = self.smoothing

        ambient = self.ambient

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
        if smoothing is not UNSET:
            field_dict["smoothing"] = smoothing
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

        _source = d.pop("source", UNSET)
        source: LambertFillSource | Unset
        if isinstance(_source, Unset):
            source = UNSET
        else:
            source = check_lambert_fill_source(_source)

        smoothing = d.pop("smoothing", UNSET)

        ambient = d.pop("ambient", UNSET)

        lambert_fill = cls(
            mode=mode,
            color=color,
            source=source,
            smoothing=smoothing,
            ambient=ambient,
        )

        return lambert_fill

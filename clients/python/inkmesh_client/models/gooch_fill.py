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

from ..models.gooch_fill_source import GoochFillSource, check_gooch_fill_source
from ..types import UNSET, Unset

T = TypeVar("T", bound="GoochFill")


@_attrs_define
class GoochFill:
    """Cool-to-warm shading (Gooch 1998): mix(cool + alpha·color, warm + beta·color, (1 + n·l)/2).

    Attributes:
        mode (Literal['gooch']):  Default: 'gooch'.
        color (str | Unset): Object color mixed into both ends (CSS hex). Default: '#c8c8c8'.
        source (GoochFillSource | Unset): Where the surface color comes from. `auto`: the asset's own colors (material
            base colors x textures x vertex colors) when the mesh has any, else this fill's color; `asset`: always the
            asset's (white where it has none); `uniform`: always this fill's color. Default: 'auto'.
        smoothing (int | Unset): Shading-normal smoothing: steps of area-weighted normal diffusion over each vertex's
            one-ring (computed once per mesh and level), so the tones of a scanned surface follow its shape, not every bump
            of the scan. 0 = off. Lines stay on the true geometry. Default: 0.
        cool (str | Unset): Color facing away from the light (CSS hex). Default: '#1f3fa8'.
        warm (str | Unset): Color facing the light (CSS hex). Default: '#d8b030'.
        alpha (float | Unset): How much of `color` the cool end takes. Default: 0.35.
        beta (float | Unset): How much of `color` the warm end takes. Default: 0.45.
    """

    mode: Literal["gooch"] = "gooch"
    color: str | Unset = "#c8c8c8"
    source: GoochFillSource | Unset = "auto"
    smoothing: int | Unset = 0
    cool: str | Unset = "#1f3fa8"
    warm: str | Unset = "#d8b030"
    alpha: float | Unset = 0.35
    beta: float | Unset = 0.45

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        color = self.color

        source: str | Unset = UNSET
        if not isinstance(self.source, Unset):
            source = self.source

        smoothing = self.smoothing

        cool = self.cool

        warm = self.warm

        alpha = self.alpha

        beta = self.beta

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
        if cool is not UNSET:
            field_dict["cool"] = cool
        if warm is not UNSET:
            field_dict["warm"] = warm
        if alpha is not UNSET:
            field_dict["alpha"] = alpha
        if beta is not UNSET:
            field_dict["beta"] = beta

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        mode = cast(Literal["gooch"], d.pop("mode"))
        if mode != "gooch":
            raise ValueError(f"mode must match const 'gooch', got '{mode}'")

        color = d.pop("color", UNSET)

        _source = d.pop("source", UNSET)
        source: GoochFillSource | Unset
        if isinstance(_source, Unset):
            source = UNSET
        else:
            source = check_gooch_fill_source(_source)

        smoothing = d.pop("smoothing", UNSET)

        cool = d.pop("cool", UNSET)

        warm = d.pop("warm", UNSET)

        alpha = d.pop("alpha", UNSET)

        beta = d.pop("beta", UNSET)

        gooch_fill = cls(
            mode=mode,
            color=color,
            source=source,
            smoothing=smoothing,
            cool=cool,
            warm=warm,
            alpha=alpha,
            beta=beta,
        )

        return gooch_fill

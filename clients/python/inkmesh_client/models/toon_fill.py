from __future__ import annotations

from collections.abc import Mapping
from typing import (
    TYPE_CHECKING,
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..models.toon_fill_ramp_filter import (
    ToonFillRampFilter,
    check_toon_fill_ramp_filter,
)
from ..models.toon_fill_source import ToonFillSource, check_toon_fill_source
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.specular import Specular
    from ..models.tone_count import ToneCount


T = TypeVar("T", bound="ToonFill")


@_attrs_define
class ToonFill:
    """Diffuse through a 1D ramp texture at s = max(l·n, 0).

    Attributes:
        mode (Literal['toon'] | Unset):  Default: 'toon'.
        tones (list[str] | ToneCount | Unset): Either a list of 2..16 colors (dark to light) or a count over a base
            color.
        ramp_filter (ToonFillRampFilter | Unset): `nearest`: hard bands; `linear`: band edges smoothed. Default:
            'nearest'.
        source (ToonFillSource | Unset): Where the surface color comes from. `auto`: the asset's own colors (material
            base colors x textures x vertex colors) when the mesh has any, else this fill's color; `asset`: always the
            asset's (white where it has none); `uniform`: always this fill's color. Default: 'auto'.
        smoothing (int | Unset): Shading-normal smoothing: steps of area-weighted normal diffusion over each vertex's
            one-ring (computed once per mesh and level), so the tones of a scanned surface follow its shape, not every bump
            of the scan. 0 = off. Lines stay on the true geometry. Default: 0.
        specular (Specular | Unset): One-tone highlight through a second 1D ramp on s = h·n (linear filtering).
    """

    mode: Literal["toon"] | Unset = "toon"
    tones: list[str] | ToneCount | Unset = UNSET
    ramp_filter: ToonFillRampFilter | Unset = "nearest"
    source: ToonFillSource | Unset = "auto"
    smoothing: int | Unset = 0
    specular: Specular | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        tones: dict[str, Any] | list[str] | Unset
        if isinstance(self.tones, Unset):
            tones = UNSET
        elif isinstance(self.tones, list):
            tones = self.tones

        else:
            tones = self.tones.to_dict()

        ramp_filter: str | Unset = UNSET
        if not isinstance(self.ramp_filter, Unset):
            ramp_filter = self.ramp_filter

        source: str | Unset = UNSET
        if not isinstance(self.source, Unset):
            source = self.source

        smoothing = self.smoothing

        specular: dict[str, Any] | Unset = UNSET
        if not isinstance(self.specular, Unset):
            specular = self.specular.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if mode is not UNSET:
            field_dict["mode"] = mode
        if tones is not UNSET:
            field_dict["tones"] = tones
        if ramp_filter is not UNSET:
            field_dict["ramp_filter"] = ramp_filter
        if source is not UNSET:
            field_dict["source"] = source
        if smoothing is not UNSET:
            field_dict["smoothing"] = smoothing
        if specular is not UNSET:
            field_dict["specular"] = specular

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.specular import Specular
        from ..models.tone_count import ToneCount

        d = dict(src_dict)
        mode = cast(Literal["toon"] | Unset, d.pop("mode", UNSET))
        if mode != "toon" and not isinstance(mode, Unset):
            raise ValueError(f"mode must match const 'toon', got '{mode}'")

        def _parse_tones(data: object) -> list[str] | ToneCount | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                tones_type_0 = cast(list[str], data)

                return tones_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            tones_type_1 = ToneCount.from_dict(data)

            return tones_type_1

        tones = _parse_tones(d.pop("tones", UNSET))

        _ramp_filter = d.pop("ramp_filter", UNSET)
        ramp_filter: ToonFillRampFilter | Unset
        if isinstance(_ramp_filter, Unset):
            ramp_filter = UNSET
        else:
            ramp_filter = check_toon_fill_ramp_filter(_ramp_filter)

        _source = d.pop("source", UNSET)
        source: ToonFillSource | Unset
        if isinstance(_source, Unset):
            source = UNSET
        else:
            source = check_toon_fill_source(_source)

        smoothing = d.pop("smoothing", UNSET)

        _specular = d.pop("specular", UNSET)
        specular: Specular | Unset
        if isinstance(_specular, Unset):
            specular = UNSET
        else:
            specular = Specular.from_dict(_specular)

        toon_fill = cls(
            mode=mode,
            tones=tones,
            ramp_filter=ramp_filter,
            source=source,
            smoothing=smoothing,
            specular=specular,
        )

        return toon_fill

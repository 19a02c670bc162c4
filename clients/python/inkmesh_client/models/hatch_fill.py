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

from ..models.hatch_fill_space import HatchFillSpace, check_hatch_fill_space
from ..types import UNSET, Unset

T = TypeVar("T", bound="HatchFill")


@_attrs_define
class HatchFill:
    """Tone from lines: the lit surface divided into ``bands`` by max(n·l, 0) (as the toon ramp
    divides it), band k (0 = darkest) drawn as parallel lines ``spacing[k]`` apart at
    ``angles[k]`` in ink ``color`` over the background; bands below ``cross_from`` add a
    crossing direction (cross-hatching).

        Attributes:
            mode (Literal['hatch']):  Default: 'hatch'.
            bands (int | Unset): Number of tone bands. Default: 4.
            color (str | Unset): Ink of the hatch lines (CSS hex). Default: '#000000'.
            width (float | Unset): Hatch line width in output pixels. Default: 1.0.
            spacing (list[float] | None | Unset): Distance between neighbouring lines of each band in output pixels, darkest
                band first, one entry per band; 0 leaves a band blank. Default: the lightest band blank, band k (0 = darkest) 4
                × width × 1.5^k.
            angles (list[float] | None | Unset): Line angle of each band in degrees, darkest band first, one entry per band:
                `screen`: counter-clockwise from the image's x axis; `object`: the angle of the slicing planes' normal in the
                model's xy plane, from its x axis. Default: 45 for every band.
            cross_from (int | Unset): Bands 0 .. cross_from - 1 (the darkest) add lines at angle + 90 (cross-hatching); 0:
                none. At most `bands`. Default: 2.
            space (HatchFillSpace | Unset): `screen`: straight parallel lines fixed to the image; `object`: the model cut by
                parallel planes, so lines stick to the surface as it turns; their density is kept near `spacing` on screen by
                nested levels (tonal art maps): lines are faded in or out in factors of 2 as the surface is seen smaller or
                larger. Default: 'screen'.
    """

    mode: Literal["hatch"] = "hatch"
    bands: int | Unset = 4
    color: str | Unset = "#000000"
    width: float | Unset = 1.0
    spacing: list[float] | None | Unset = UNSET
    angles: list[float] | None | Unset = UNSET
    cross_from: int | Unset = 2
    space: HatchFillSpace | Unset = "screen"

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        bands = self.bands

        color = self.color

        width = self.width

        spacing: list[float] | None | Unset
        if isinstance(self.spacing, Unset):
            spacing = UNSET
        elif isinstance(self.spacing, list):
            spacing = self.spacing

        else:
            spacing = self.spacing

        angles: list[float] | None | Unset
        if isinstance(self.angles, Unset):
            angles = UNSET
        elif isinstance(self.angles, list):
            angles = self.angles

        else:
            angles = self.angles

        cross_from = self.cross_from

        space: str | Unset = UNSET
        if not isinstance(self.space, Unset):
            space = self.space

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mode": mode,
            }
        )
        if bands is not UNSET:
            field_dict["bands"] = bands
        if color is not UNSET:
            field_dict["color"] = color
        if width is not UNSET:
            field_dict["width"] = width
        if spacing is not UNSET:
            field_dict["spacing"] = spacing
        if angles is not UNSET:
            field_dict["angles"] = angles
        if cross_from is not UNSET:
            field_dict["cross_from"] = cross_from
        if space is not UNSET:
            field_dict["space"] = space

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        mode = cast(Literal["hatch"], d.pop("mode"))
        if mode != "hatch":
            raise ValueError(f"mode must match const 'hatch', got '{mode}'")

        bands = d.pop("bands", UNSET)

        color = d.pop("color", UNSET)

        width = d.pop("width", UNSET)

        def _parse_spacing(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                spacing_type_0 = cast(list[float], data)

                return spacing_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        spacing = _parse_spacing(d.pop("spacing", UNSET))

        def _parse_angles(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                angles_type_0 = cast(list[float], data)

                return angles_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        angles = _parse_angles(d.pop("angles", UNSET))

        cross_from = d.pop("cross_from", UNSET)

        _space = d.pop("space", UNSET)
        space: HatchFillSpace | Unset
        if isinstance(_space, Unset):
            space = UNSET
        else:
            space = check_hatch_fill_space(_space)

        hatch_fill = cls(
            mode=mode,
            bands=bands,
            color=color,
            width=width,
            spacing=spacing,
            angles=angles,
            cross_from=cross_from,
            space=space,
        )

        return hatch_fill

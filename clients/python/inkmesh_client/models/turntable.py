from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Turntable")


@_attrs_define
class Turntable:
    """``frames`` orbit views all around the up (+Y) axis, evenly spaced, one elevation.

    Attributes:
        frames (int | Unset): Number of views (frames). Default: 36.
        elevation (float | Unset): Degrees above the horizontal plane. Default: 20.0.
        start_azimuth (float | Unset): Azimuth of the first frame, degrees; frame i is at start_azimuth + i × 360 /
            frames. Default: 0.0.
    """

    frames: int | Unset = 36
    elevation: float | Unset = 20.0
    start_azimuth: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        frames = self.frames

        elevation = self.elevation

        start_azimuth = self.start_azimuth

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if frames is not UNSET:
            field_dict["frames"] = frames
        if elevation is not UNSET:
            field_dict["elevation"] = elevation
        if start_azimuth is not UNSET:
            field_dict["start_azimuth"] = start_azimuth

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        frames = d.pop("frames", UNSET)

        elevation = d.pop("elevation", UNSET)

        start_azimuth = d.pop("start_azimuth", UNSET)

        turntable = cls(
            frames=frames,
            elevation=elevation,
            start_azimuth=start_azimuth,
        )

        return turntable

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ToneCount")


@_attrs_define
class ToneCount:
    """``count`` tones over a base color, from ``dark`` × color up to the color.

    Attributes:
        count (int | Unset): Number of tones. Default: 3.
        color (str | Unset): The lightest tone (CSS hex). Default: '#f0a040'.
        dark (float | Unset): Brightness of the darkest tone (fraction of color). Default: 0.35.
    """

    count: int | Unset = 3
    color: str | Unset = "#f0a040"
    dark: float | Unset = 0.35

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        color = self.color

        dark = self.dark

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if count is not UNSET:
            field_dict["count"] = count
        if color is not UNSET:
            field_dict["color"] = color
        if dark is not UNSET:
            field_dict["dark"] = dark

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        count = d.pop("count", UNSET)

        color = d.pop("color", UNSET)

        dark = d.pop("dark", UNSET)

        tone_count = cls(
            count=count,
            color=color,
            dark=dark,
        )

        return tone_count

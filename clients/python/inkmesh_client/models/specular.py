from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Specular")


@_attrs_define
class Specular:
    """One-tone highlight through a second 1D ramp on s = h·n (linear filtering).

    Attributes:
        enabled (bool | Unset): Draw the highlight. Default: True.
        threshold (float | Unset): h·n above which the highlight is drawn. Default: 0.97.
        color (str | Unset): Highlight color (CSS hex). Default: '#ffffff'.
    """

    enabled: bool | Unset = True
    threshold: float | Unset = 0.97
    color: str | Unset = "#ffffff"

    def to_dict(self) -> dict[str, Any]:
        enabled = self.enabled

        threshold = self.threshold

        color = self.color

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if enabled is not UNSET:
            field_dict["enabled"] = enabled
        if threshold is not UNSET:
            field_dict["threshold"] = threshold
        if color is not UNSET:
            field_dict["color"] = color

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        enabled = d.pop("enabled", UNSET)

        threshold = d.pop("threshold", UNSET)

        color = d.pop("color", UNSET)

        specular = cls(
            enabled=enabled,
            threshold=threshold,
            color=color,
        )

        return specular

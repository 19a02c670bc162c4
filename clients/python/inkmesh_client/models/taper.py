from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Taper")


@_attrs_define
class Taper:
    """Width going to 0 toward a stroke's ends.

    Attributes:
        start (float | Unset): Pixels of length from the start. Default: 0.0.
        end (float | Unset): Pixels of length to the end. Default: 0.0.
    """

    start: float | Unset = 0.0
    end: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        start = self.start

        end = self.end

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if start is not UNSET:
            field_dict["start"] = start
        if end is not UNSET:
            field_dict["end"] = end

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        start = d.pop("start", UNSET)

        end = d.pop("end", UNSET)

        taper = cls(
            start=start,
            end=end,
        )

        return taper

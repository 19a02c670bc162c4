from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Offset")


@_attrs_define
class Offset:
    """glPolygonOffset(factor, units) used by every method that pushes the fill back.

    Attributes:
        factor (float | Unset): Depth-slope factor, per pixel of line reach: the fill is pushed back by factor × slope ×
            (half the widest line + 1 px). Default: 1.0.
        units (float | Unset): Constant push in depth-buffer units. Default: 1.0.
    """

    factor: float | Unset = 1.0
    units: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        factor = self.factor

        units = self.units

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if factor is not UNSET:
            field_dict["factor"] = factor
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        factor = d.pop("factor", UNSET)

        units = d.pop("units", UNSET)

        offset = cls(
            factor=factor,
            units=units,
        )

        return offset

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="DepthThickness")


@_attrs_define
class DepthThickness:
    """Width multipliers at the mesh's nearest and farthest points (linear in depth between).

    Attributes:
        near (float | Unset):  Default: 1.0.
        far (float | Unset):  Default: 1.0.
    """

    near: float | Unset = 1.0
    far: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        near = self.near

        far = self.far

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if near is not UNSET:
            field_dict["near"] = near
        if far is not UNSET:
            field_dict["far"] = far

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        near = d.pop("near", UNSET)

        far = d.pop("far", UNSET)

        depth_thickness = cls(
            near=near,
            far=far,
        )

        return depth_thickness

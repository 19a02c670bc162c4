from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.light_space import LightSpace, check_light_space
from ..types import UNSET, Unset

T = TypeVar("T", bound="Light")


@_attrs_define
class Light:
    """
    Attributes:
        direction (list[float] | Unset): Direction toward the light (normalised by the renderer).
        space (LightSpace | Unset): `view`: fixed to the camera (x right, y up, +z toward the viewer). Default: 'view'.
    """

    direction: list[float] | Unset = UNSET
    space: LightSpace | Unset = "view"

    def to_dict(self) -> dict[str, Any]:
        direction: list[float] | Unset = UNSET
        if not isinstance(self.direction, Unset):
            direction = self.direction

        space: str | Unset = UNSET
        if not isinstance(self.space, Unset):
            space = self.space

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if direction is not UNSET:
            field_dict["direction"] = direction
        if space is not UNSET:
            field_dict["space"] = space

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        direction = cast(list[float], d.pop("direction", UNSET))

        _space = d.pop("space", UNSET)
        space: LightSpace | Unset
        if isinstance(_space, Unset):
            space = UNSET
        else:
            space = check_light_space(_space)

        light = cls(
            direction=direction,
            space=space,
        )

        return light

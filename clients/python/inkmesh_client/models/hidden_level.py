from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.hidden_level_mode import HiddenLevelMode, check_hidden_level_mode
from ..types import UNSET, Unset

T = TypeVar("T", bound="HiddenLevel")


@_attrs_define
class HiddenLevel:
    """The style of hidden lines at one occlusion level.

    Attributes:
        mode (HiddenLevelMode | Unset): `dashed` or `faint` (solid). Default: 'dashed'.
        color (str | Unset): Line color (CSS hex). Default: '#7f7f7f'.
        width (float | Unset): Line width in output pixels. Default: 1.0.
        dash (float | Unset): Dash length in pixels. Default: 6.0.
    """

    mode: HiddenLevelMode | Unset = "dashed"
    color: str | Unset = "#7f7f7f"
    width: float | Unset = 1.0
    dash: float | Unset = 6.0

    def to_dict(self) -> dict[str, Any]:
        mode: str | Unset = UNSET
        if not isinstance(self.mode, Unset):
            mode = self.mode

        color = self.color

        width = self.width

        dash = self.dash

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if mode is not UNSET:
            field_dict["mode"] = mode
        if color is not UNSET:
            field_dict["color"] = color
        if width is not UNSET:
            field_dict["width"] = width
        if dash is not UNSET:
            field_dict["dash"] = dash

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        _mode = d.pop("mode", UNSET)
        mode: HiddenLevelMode | Unset
        if isinstance(_mode, Unset):
            mode = UNSET
        else:
            mode = check_hidden_level_mode(_mode)

        color = d.pop("color", UNSET)

        width = d.pop("width", UNSET)

        dash = d.pop("dash", UNSET)

        hidden_level = cls(
            mode=mode,
            color=color,
            width=width,
            dash=dash,
        )

        return hidden_level

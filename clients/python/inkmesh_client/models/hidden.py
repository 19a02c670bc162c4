from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.hidden_mode import HiddenMode, check_hidden_mode
from ..types import UNSET, Unset

T = TypeVar("T", bound="Hidden")


@_attrs_define
class Hidden:
    """
    Attributes:
        mode (HiddenMode | Unset): `off`: hidden lines removed; `dashed`/`faint`: also drawn in their own style; `show`:
            no removal at all (x-ray). Default: 'off'.
        color (str | Unset): Hidden-line color (CSS hex). Default: '#7f7f7f'.
        width (float | Unset): Hidden-line width in output pixels. Default: 1.0.
        dash (float | Unset): Dash length in pixels. Default: 6.0.
    """

    mode: HiddenMode | Unset = "off"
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
        mode: HiddenMode | Unset
        if isinstance(_mode, Unset):
            mode = UNSET
        else:
            mode = check_hidden_mode(_mode)

        color = d.pop("color", UNSET)

        width = d.pop("width", UNSET)

        dash = d.pop("dash", UNSET)

        hidden = cls(
            mode=mode,
            color=color,
            width=width,
            dash=dash,
        )

        return hidden

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.hidden_mode import HiddenMode, check_hidden_mode
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.hidden_level import HiddenLevel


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
        levels (int | None | Unset): Draw hidden lines only up to this many surfaces in front of them (1: just behind
            the first surface); default: all. Needs mode `dashed` or `faint`.
        style_by_level (list[HiddenLevel] | None | Unset): Styles for hidden lines behind 1, 2, … surfaces; deeper ones
            take the last (up to `levels`). Needs mode `dashed` or `faint`.
    """

    mode: HiddenMode | Unset = "off"
    color: str | Unset = "#7f7f7f"
    width: float | Unset = 1.0
    dash: float | Unset = 6.0
    levels: int | None | Unset = UNSET
    style_by_level: list[HiddenLevel] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        mode: str | Unset = UNSET
        if not isinstance(self.mode, Unset):
            mode = self.mode

        color = self.color

        width = self.width

        dash = self.dash

        levels: int | None | Unset
        if isinstance(self.levels, Unset):
            levels = UNSET
        else:
            levels = self.levels

        style_by_level: list[dict[str, Any]] | None | Unset
        if isinstance(self.style_by_level, Unset):
            style_by_level = UNSET
        elif isinstance(self.style_by_level, list):
            style_by_level = []
            for style_by_level_type_0_item_data in self.style_by_level:
                style_by_level_type_0_item = style_by_level_type_0_item_data.to_dict()
                style_by_level.append(style_by_level_type_0_item)

        else:
            style_by_level = self.style_by_level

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
        if levels is not UNSET:
            field_dict["levels"] = levels
        if style_by_level is not UNSET:
            field_dict["style_by_level"] = style_by_level

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.hidden_level import HiddenLevel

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

        def _parse_levels(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        levels = _parse_levels(d.pop("levels", UNSET))

        def _parse_style_by_level(data: object) -> list[HiddenLevel] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                style_by_level_type_0 = []
                _style_by_level_type_0 = data
                for style_by_level_type_0_item_data in _style_by_level_type_0:
                    style_by_level_type_0_item = HiddenLevel.from_dict(
                        style_by_level_type_0_item_data
                    )

                    style_by_level_type_0.append(style_by_level_type_0_item)

                return style_by_level_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[HiddenLevel] | None | Unset, data)

        style_by_level = _parse_style_by_level(d.pop("style_by_level", UNSET))

        hidden = cls(
            mode=mode,
            color=color,
            width=width,
            dash=dash,
            levels=levels,
            style_by_level=style_by_level,
        )

        return hidden

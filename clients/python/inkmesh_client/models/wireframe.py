from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.wireframe_method import WireframeMethod, check_wireframe_method
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.stroke_style import StrokeStyle


T = TypeVar("T", bound="Wireframe")


@_attrs_define
class Wireframe:
    """
    Attributes:
        enabled (bool | Unset):  Default: False.
        width (float | Unset): Width in pixels of the output image. Default: 1.0.
        color (str | Unset): Line color (CSS hex; #rrggbbaa for translucent). Default: '#000000'.
        stroke (None | StrokeStyle | Unset): Stroke style along the chained strokes; none: the fast GPU lines.
        method (WireframeMethod | Unset): How lines win the z conflict with the fill: `polygon_offset` (two passes),
            `stencil` (exact, per polygon, slow), `texture` (1D line texture, one pass). Default: 'polygon_offset'.
    """

    enabled: bool | Unset = False
    width: float | Unset = 1.0
    color: str | Unset = "#000000"
    stroke: None | StrokeStyle | Unset = UNSET
    method: WireframeMethod | Unset = "polygon_offset"

    def to_dict(self) -> dict[str, Any]:
        from ..models.stroke_style import StrokeStyle

        enabled = self.enabled

        width = self.width

        color = self.color

        stroke: dict[str, Any] | None | Unset
        if isinstance(self.stroke, Unset):
            stroke = UNSET
        elif isinstance(self.stroke, StrokeStyle):
            stroke = self.stroke.to_dict()
        else:
            stroke = self.stroke

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if enabled is not UNSET:
            field_dict["enabled"] = enabled
        if width is not UNSET:
            field_dict["width"] = width
        if color is not UNSET:
            field_dict["color"] = color
        if stroke is not UNSET:
            field_dict["stroke"] = stroke
        if method is not UNSET:
            field_dict["method"] = method

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.stroke_style import StrokeStyle

        d = dict(src_dict)
        enabled = d.pop("enabled", UNSET)

        width = d.pop("width", UNSET)

        color = d.pop("color", UNSET)

        def _parse_stroke(data: object) -> None | StrokeStyle | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                stroke_type_0 = StrokeStyle.from_dict(data)

                return stroke_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | StrokeStyle | Unset, data)

        stroke = _parse_stroke(d.pop("stroke", UNSET))

        _method = d.pop("method", UNSET)
        method: WireframeMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = check_wireframe_method(_method)

        wireframe = cls(
            enabled=enabled,
            width=width,
            color=color,
            stroke=stroke,
            method=method,
        )

        return wireframe

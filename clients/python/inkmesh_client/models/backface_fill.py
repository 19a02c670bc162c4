from __future__ import annotations

from collections.abc import Mapping
from typing import (
    TYPE_CHECKING,
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.stroke_style import StrokeStyle


T = TypeVar("T", bound="BackfaceFill")


@_attrs_define
class BackfaceFill:
    """Inverted hull: back faces filled in ``color``, pushed toward the viewer.

    Attributes:
        method (Literal['backface_fill']):  Default: 'backface_fill'.
        enabled (bool | Unset): Draw this line type. Default: True.
        width (float | Unset): Width in pixels of the output image. Default: 2.5.
        color (str | Unset): Line color (CSS hex; #rrggbbaa for translucent). Default: '#000000'.
        stroke (None | StrokeStyle | Unset): Stroke style along the chained strokes; none: the fast GPU lines.
        offset (float | None | Unset): Push of the back faces in pixels; controls the thickness. Default: width.
    """

    method: Literal["backface_fill"] = "backface_fill"
    enabled: bool | Unset = True
    width: float | Unset = 2.5
    color: str | Unset = "#000000"
    stroke: None | StrokeStyle | Unset = UNSET
    offset: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.stroke_style import StrokeStyle

        method = self.method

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

        offset: float | None | Unset
        if isinstance(self.offset, Unset):
            offset = UNSET
        else:
            offset = self.offset

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "method": method,
            }
        )
        if enabled is not UNSET:
            field_dict["enabled"] = enabled
        if width is not UNSET:
            field_dict["width"] = width
        if color is not UNSET:
            field_dict["color"] = color
        if stroke is not UNSET:
            field_dict["stroke"] = stroke
        if offset is not UNSET:
            field_dict["offset"] = offset

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.stroke_style import StrokeStyle

        d = dict(src_dict)
        method = cast(Literal["backface_fill"], d.pop("method"))
        if method != "backface_fill":
            raise ValueError(f"method must match const 'backface_fill', got '{method}'")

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

        def _parse_offset(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        offset = _parse_offset(d.pop("offset", UNSET))

        backface_fill = cls(
            method=method,
            enabled=enabled,
            width=width,
            color=color,
            stroke=stroke,
            offset=offset,
        )

        return backface_fill

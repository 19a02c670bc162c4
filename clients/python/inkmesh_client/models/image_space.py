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


T = TypeVar("T", bound="ImageSpace")


@_attrs_define
class ImageSpace:
    """Edges from depth and normal discontinuities of the rendered buffers.

    Attributes:
        method (Literal['image_space']):  Default: 'image_space'.
        enabled (bool | Unset): Draw this line type. Default: True.
        width (float | Unset): Width in pixels of the output image. Default: 2.5.
        color (str | Unset): Line color (CSS hex; #rrggbbaa for translucent). Default: '#000000'.
        stroke (None | StrokeStyle | Unset): Stroke style along the chained strokes; none: the fast GPU lines.
        depth_threshold (float | Unset): Depth jump, as a fraction of the bounding-sphere diameter. Default: 0.02.
        normal_threshold (float | Unset): Normal change between neighbours. Default: 50.0.
    """

    method: Literal["image_space"] = "image_space"
    enabled: bool | Unset = True
    width: float | Unset = 2.5
    color: str | Unset = "#000000"
    stroke: None | StrokeStyle | Unset = UNSET
    depth_threshold: float | Unset = 0.02
    normal_threshold: float | Unset = 50.0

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

        depth_threshold = self.depth_threshold

        normal_threshold = self.normal_threshold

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
        if depth_threshold is not UNSET:
            field_dict["depth_threshold"] = depth_threshold
        if normal_threshold is not UNSET:
            field_dict["normal_threshold"] = normal_threshold

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.stroke_style import StrokeStyle

        d = dict(src_dict)
        method = cast(Literal["image_space"], d.pop("method"))
        if method != "image_space":
            raise ValueError(f"method must match const 'image_space', got '{method}'")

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

        depth_threshold = d.pop("depth_threshold", UNSET)

        normal_threshold = d.pop("normal_threshold", UNSET)

        image_space = cls(
            method=method,
            enabled=enabled,
            width=width,
            color=color,
            stroke=stroke,
            depth_threshold=depth_threshold,
            normal_threshold=normal_threshold,
        )

        return image_space

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.stroke_style_caps import StrokeStyleCaps, check_stroke_style_caps
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.depth_thickness import DepthThickness
    from ..models.sketch import Sketch
    from ..models.taper import Taper


T = TypeVar("T", bound="StrokeStyle")


@_attrs_define
class StrokeStyle:
    """How a line type's chained strokes are drawn along their length. Any style draws the
    strokes from the vector drawing (visibility, chaining), for PNG rasterized from it.

        Attributes:
            taper (None | Taper | Unset):
            thickness_by_depth (DepthThickness | None | Unset):
            dash (list[float] | None | Unset): Dash pattern along each stroke in pixels: on, off, on, … (repeated).
            caps (StrokeStyleCaps | Unset):  Default: 'round'.
            opacity (float | Unset):  Default: 1.0.
            sketch (None | Sketch | Unset):
    """

    taper: None | Taper | Unset = UNSET
    thickness_by_depth: DepthThickness | None | Unset = UNSET
    dash: list[float] | None | Unset = UNSET
    caps: StrokeStyleCaps | Unset = "round"
    opacity: float | Unset = 1.0
    sketch: None | Sketch | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.depth_thickness import DepthThickness
        from ..models.sketch import Sketch
        from ..models.taper import Taper

        taper: dict[str, Any] | None | Unset
        if isinstance(self.taper, Unset):
            taper = UNSET
        elif isinstance(self.taper, Taper):
            taper = self.taper.to_dict()
        else:
            taper = self.taper

        thickness_by_depth: dict[str, Any] | None | Unset
        if isinstance(self.thickness_by_depth, Unset):
            thickness_by_depth = UNSET
        elif isinstance(self.thickness_by_depth, DepthThickness):
            thickness_by_depth = self.thickness_by_depth.to_dict()
        else:
            thickness_by_depth = self.thickness_by_depth

        dash: list[float] | None | Unset
        if isinstance(self.dash, Unset):
            dash = UNSET
        elif isinstance(self.dash, list):
            dash = self.dash

        else:
            dash = self.dash

        caps: str | Unset = UNSET
        if not isinstance(self.caps, Unset):
            caps = self.caps

        opacity = self.opacity

        sketch: dict[str, Any] | None | Unset
        if isinstance(self.sketch, Unset):
            sketch = UNSET
        elif isinstance(self.sketch, Sketch):
            sketch = self.sketch.to_dict()
        else:
            sketch = self.sketch

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if taper is not UNSET:
            field_dict["taper"] = taper
        if thickness_by_depth is not UNSET:
            field_dict["thickness_by_depth"] = thickness_by_depth
        if dash is not UNSET:
            field_dict["dash"] = dash
        if caps is not UNSET:
            field_dict["caps"] = caps
        if opacity is not UNSET:
            field_dict["opacity"] = opacity
        if sketch is not UNSET:
            field_dict["sketch"] = sketch

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.depth_thickness import DepthThickness
        from ..models.sketch import Sketch
        from ..models.taper import Taper

        d = dict(src_dict)

        def _parse_taper(data: object) -> None | Taper | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                taper_type_0 = Taper.from_dict(data)

                return taper_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Taper | Unset, data)

        taper = _parse_taper(d.pop("taper", UNSET))

        def _parse_thickness_by_depth(data: object) -> DepthThickness | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                thickness_by_depth_type_0 = DepthThickness.from_dict(data)

                return thickness_by_depth_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DepthThickness | None | Unset, data)

        thickness_by_depth = _parse_thickness_by_depth(
            d.pop("thickness_by_depth", UNSET)
        )

        def _parse_dash(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                dash_type_0 = cast(list[float], data)

                return dash_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        dash = _parse_dash(d.pop("dash", UNSET))

        _caps = d.pop("caps", UNSET)
        caps: StrokeStyleCaps | Unset
        if isinstance(_caps, Unset):
            caps = UNSET
        else:
            caps = check_stroke_style_caps(_caps)

        opacity = d.pop("opacity", UNSET)

        def _parse_sketch(data: object) -> None | Sketch | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                sketch_type_0 = Sketch.from_dict(data)

                return sketch_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Sketch | Unset, data)

        sketch = _parse_sketch(d.pop("sketch", UNSET))

        stroke_style = cls(
            taper=taper,
            thickness_by_depth=thickness_by_depth,
            dash=dash,
            caps=caps,
            opacity=opacity,
            sketch=sketch,
        )

        return stroke_style

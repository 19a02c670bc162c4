from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.output_antialias import OutputAntialias, check_output_antialias
from ..models.output_background_type_1 import (
    OutputBackgroundType1,
    check_output_background_type_1,
)
from ..models.output_format import OutputFormat, check_output_format
from ..models.output_svg_fill import OutputSvgFill, check_output_svg_fill
from ..types import UNSET, Unset

T = TypeVar("T", bound="Output")


@_attrs_define
class Output:
    """
    Attributes:
        format_ (OutputFormat | Unset): `png`: 8-bit RGBA raster. `svg`: vector line drawing. Default: 'png'.
        width (int | Unset): Pixels; the service may set a lower limit. Default: 800.
        height (int | Unset): Pixels; the service may set a lower limit. Default: 800.
        background (OutputBackgroundType1 | str | Unset): CSS hex color, or `transparent` for an alpha background.
            Default: '#ffffff'.
        antialias (OutputAntialias | Unset): Samples per pixel: 1 = off; 2 or 4 = MSAA where the GL context offers that
            many samples, otherwise supersampling. Default: 4.
        svg_fill (OutputSvgFill | Unset): The surface under the lines of an SVG (`format = svg` only): `none`: lines
            only (pen plotters, laser cutters); `raster`: the fill pass as an embedded PNG layer; `vector`: the fill's tone
            regions as filled vector shapes (toon bands exactly; flat as one region; lambert and gooch posterized into 8
            bands). Default: 'none'.
    """

    format_: OutputFormat | Unset = "png"
    width: int | Unset = 800
    height: int | Unset = 800
    background: OutputBackgroundType1 | str | Unset = "#ffffff"
    antialias: OutputAntialias | Unset = 4
    svg_fill: OutputSvgFill | Unset = "none"

    def to_dict(self) -> dict[str, Any]:
        format_: str | Unset = UNSET
        if not isinstance(self.format_, Unset):
            format_ = self.format_

        width = self.width

        height = self.height

        background: str | Unset
        if isinstance(self.background, Unset):
            background = UNSET
        elif isinstance(self.background, str):
            background = self.background
        else:
            background = self.background

        antialias: int | Unset = UNSET
        if not isinstance(self.antialias, Unset):
            antialias = self.antialias

        svg_fill: str | Unset = UNSET
        if not isinstance(self.svg_fill, Unset):
            svg_fill = self.svg_fill

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if format_ is not UNSET:
            field_dict["format"] = format_
        if width is not UNSET:
            field_dict["width"] = width
        if height is not UNSET:
            field_dict["height"] = height
        if background is not UNSET:
            field_dict["background"] = background
        if antialias is not UNSET:
            field_dict["antialias"] = antialias
        if svg_fill is not UNSET:
            field_dict["svg_fill"] = svg_fill

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        _format_ = d.pop("format", UNSET)
        format_: OutputFormat | Unset
        if isinstance(_format_, Unset):
            format_ = UNSET
        else:
            format_ = check_output_format(_format_)

        width = d.pop("width", UNSET)

        height = d.pop("height", UNSET)

        def _parse_background(data: object) -> OutputBackgroundType1 | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                background_type_1 = check_output_background_type_1(data)

                return background_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(OutputBackgroundType1 | str | Unset, data)

        background = _parse_background(d.pop("background", UNSET))

        _antialias = d.pop("antialias", UNSET)
        antialias: OutputAntialias | Unset
        if isinstance(_antialias, Unset):
            antialias = UNSET
        else:
            antialias = check_output_antialias(_antialias)

        _svg_fill = d.pop("svg_fill", UNSET)
        svg_fill: OutputSvgFill | Unset
        if isinstance(_svg_fill, Unset):
            svg_fill = UNSET
        else:
            svg_fill = check_output_svg_fill(_svg_fill)

        output = cls(
            format_=format_,
            width=width,
            height=height,
            background=background,
            antialias=antialias,
            svg_fill=svg_fill,
        )

        return output

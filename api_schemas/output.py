"""Output image: format, size, background, antialiasing."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from api_schemas.base import Background, Strict

Side = Annotated[int, Field(ge=1, le=4096, description="Pixels; the service may set a lower limit.")]


class Output(Strict):
    format: Literal["png", "svg"] = Field(
        "png", description="`png`: 8-bit RGBA raster. `svg`: vector line drawing."
    )
    width: Side = 800
    height: Side = 800
    background: Background = Field(
        "#ffffff", description="CSS hex color, or `transparent` for an alpha background."
    )
    antialias: Literal[1, 2, 4] = Field(
        4,
        description="Samples per pixel: 1 = off; 2 or 4 = MSAA where the GL context offers "
        "that many samples, otherwise supersampling.",
    )
    svg_fill: Literal["none", "raster", "vector"] = Field(
        "none",
        description="The surface under the lines of an SVG (`format = svg` only): `none`: lines "
        "only (pen plotters, laser cutters); `raster`: the fill pass as an embedded PNG layer; "
        "`vector`: the fill's tone regions as filled vector shapes (toon bands exactly; flat as "
        "one region; lambert and gooch posterized into 8 bands).",
    )

"""Surface fill: one model per mode, discriminated by ``mode``."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from api_schemas.base import Color, Strict, Unit


class NoFill(Strict):
    """Background only; the surface still writes depth so hidden lines are removed."""

    mode: Literal["none"] = "none"


class FlatFill(Strict):
    """The base color, unlit: exactly this color on every pixel of the object."""

    mode: Literal["flat"] = "flat"
    color: Color = "#d0d0d0"


class LambertFill(Strict):
    """color × max(n·l, 0) + color × ambient."""

    mode: Literal["lambert"] = "lambert"
    color: Color = "#d0d0d0"
    ambient: Unit = Field(0.15, description="Fraction of the color on unlit parts.")


class ToneCount(Strict):
    """``count`` tones over a base color, from ``dark`` × color up to the color."""

    count: Annotated[int, Field(ge=2, le=16)] = 3
    color: Color = "#f0a040"
    dark: Unit = Field(0.35, description="Brightness of the darkest tone (fraction of color).")


ToneList = Annotated[
    list[Color], Field(min_length=2, max_length=16, description="Tone colors, dark to light.")
]


class Specular(Strict):
    """One-tone highlight through a second 1D ramp on s = h·n (linear filtering)."""

    enabled: bool = True
    threshold: Annotated[float, Field(gt=0, lt=1)] = Field(
        0.97, description="h·n above which the highlight is drawn."
    )
    color: Color = "#ffffff"


class ToonFill(Strict):
    """Diffuse through a 1D ramp texture at s = max(l·n, 0)."""

    mode: Literal["toon"] = "toon"
    tones: ToneList | ToneCount = Field(
        default_factory=ToneCount,
        description="Either a list of 2..16 colors (dark to light) or a count over a base color.",
    )
    ramp_filter: Literal["nearest", "linear"] = Field(
        "nearest", description="`nearest`: hard bands; `linear`: band edges smoothed."
    )
    specular: Specular = Field(default_factory=Specular)


class GoochFill(Strict):
    """Cool-to-warm shading (Gooch 1998): mix(cool + alpha·color, warm + beta·color, (1 + n·l)/2)."""

    mode: Literal["gooch"] = "gooch"
    color: Color = "#c8c8c8"
    cool: Color = "#1f3fa8"
    warm: Color = "#d8b030"
    alpha: Unit = 0.35
    beta: Unit = 0.45


Fill = Annotated[
    NoFill | FlatFill | LambertFill | ToonFill | GoochFill, Field(discriminator="mode")
]

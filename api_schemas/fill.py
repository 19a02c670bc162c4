"""Surface fill: one model per mode, discriminated by ``mode``."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from api_schemas.base import Color, Strict, Unit

FillSource = Literal["auto", "asset", "uniform"]


def _source() -> FillSource:
    return Field(
        "auto",
        description="Where the surface color comes from. `auto`: the asset's own colors (material "
        "base colors x textures x vertex colors) when the mesh has any, else this fill's color; "
        "`asset`: always the asset's (white where it has none); `uniform`: always this fill's color.",
    )


Smoothing = Annotated[int, Field(
    ge=0, le=64,
    description="Shading-normal smoothing: steps of area-weighted normal diffusion over each "
    "vertex's one-ring (computed once per mesh and level), so the tones of a scanned surface "
    "follow its shape, not every bump of the scan. 0 = off. Lines stay on the true geometry.",
)]


class NoFill(Strict):
    """Background only; the surface still writes depth so hidden lines are removed."""

    mode: Literal["none"] = Field("none", description="Selects the fill; each mode has its own fields.")


class FlatFill(Strict):
    """The base color, unlit: exactly this color on every pixel of the object."""

    mode: Literal["flat"] = "flat"
    color: Color = Field("#d0d0d0", description="Surface color (CSS hex).")
    source: FillSource = _source()


class LambertFill(Strict):
    """color × max(n·l, 0) + color × ambient."""

    mode: Literal["lambert"] = "lambert"
    color: Color = Field("#d0d0d0", description="Surface color (CSS hex).")
    source: FillSource = _source()
    smoothing: Smoothing = 0
    ambient: Unit = Field(0.15, description="Fraction of the color on unlit parts.")


class ToneCount(Strict):
    """``count`` tones over a base color, from ``dark`` × color up to the color."""

    count: Annotated[int, Field(ge=2, le=16)] = Field(3, description="Number of tones.")
    color: Color = Field("#f0a040", description="The lightest tone (CSS hex).")
    dark: Unit = Field(0.35, description="Brightness of the darkest tone (fraction of color).")


ToneList = Annotated[
    list[Color], Field(min_length=2, max_length=16, description="Tone colors, dark to light.")
]


class Specular(Strict):
    """One-tone highlight through a second 1D ramp on s = h·n (linear filtering)."""

    enabled: bool = Field(True, description="Draw the highlight.")
    threshold: Annotated[float, Field(gt=0, lt=1)] = Field(
        0.97, description="h·n above which the highlight is drawn."
    )
    color: Color = Field("#ffffff", description="Highlight color (CSS hex).")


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
    source: FillSource = _source()
    smoothing: Smoothing = 0
    specular: Specular = Field(default_factory=Specular)


class GoochFill(Strict):
    """Cool-to-warm shading (Gooch 1998): mix(cool + alpha·color, warm + beta·color, (1 + n·l)/2)."""

    mode: Literal["gooch"] = "gooch"
    color: Color = Field("#c8c8c8", description="Object color mixed into both ends (CSS hex).")
    source: FillSource = _source()
    smoothing: Smoothing = 0
    cool: Color = Field("#1f3fa8", description="Color facing away from the light (CSS hex).")
    warm: Color = Field("#d8b030", description="Color facing the light (CSS hex).")
    alpha: Unit = Field(0.35, description="How much of `color` the cool end takes.")
    beta: Unit = Field(0.45, description="How much of `color` the warm end takes.")


HatchSpacing = Annotated[float, Field(ge=0, le=256)]
HatchAngle = Annotated[float, Field(ge=-360, le=360)]


class HatchFill(Strict):
    """Tone from lines: the lit surface divided into ``bands`` by max(n·l, 0) (as the toon ramp
    divides it), band k (0 = darkest) drawn as parallel lines ``spacing[k]`` apart at
    ``angles[k]`` in ink ``color`` over the background; bands below ``cross_from`` add a
    crossing direction (cross-hatching)."""

    mode: Literal["hatch"] = "hatch"
    bands: Annotated[int, Field(ge=2, le=8)] = Field(4, description="Number of tone bands.")
    color: Color = Field("#000000", description="Ink of the hatch lines (CSS hex).")
    width: Annotated[float, Field(ge=0.25, le=16)] = Field(1.0, description="Hatch line width in output pixels.")
    spacing: Annotated[list[HatchSpacing], Field(min_length=2, max_length=8)] | None = Field(
        None,
        description="Distance between neighbouring lines of each band in output pixels, darkest "
        "band first, one entry per band; 0 leaves a band blank. Default: the lightest band blank, "
        "band k (0 = darkest) 4 × width × 1.5^k.",
    )
    angles: Annotated[list[HatchAngle], Field(min_length=2, max_length=8)] | None = Field(
        None,
        description="Line angle of each band in degrees, darkest band first, one entry per band: "
        "`screen`: counter-clockwise from the image's x axis; `object`: the angle of the slicing "
        "planes' normal in the model's xy plane, from its x axis. Default: 45 for every band.",
    )
    cross_from: Annotated[int, Field(ge=0, le=8)] = Field(
        2, description="Bands 0 .. cross_from - 1 (the darkest) add lines at angle + 90 "
        "(cross-hatching); 0: none. At most `bands`.",
    )
    space: Literal["screen", "object"] = Field(
        "screen",
        description="`screen`: straight parallel lines fixed to the image; `object`: the model cut "
        "by parallel planes, so lines stick to the surface as it turns; their density is kept near "
        "`spacing` on screen by nested levels (tonal art maps): lines are faded in or out in factors "
        "of 2 as the surface is seen smaller or larger.",
    )

    @model_validator(mode="after")
    def _per_band(self) -> HatchFill:
        for name in ("spacing", "angles"):
            values = getattr(self, name)
            if values is not None and len(values) != self.bands:
                raise ValueError(f"{name} has {len(values)} entries; it needs one per band ({self.bands})")
        if self.cross_from > self.bands:
            raise ValueError(f"cross_from ({self.cross_from}) is more than bands ({self.bands})")
        for k, s in enumerate(self.spacing or ()):
            if 0 < s <= self.width:
                raise ValueError(f"spacing[{k}] = {s} is not more than the line width {self.width}: "
                                 "the band would be solid ink (0 leaves it blank)")
        return self


Fill = Annotated[
    NoFill | FlatFill | LambertFill | ToonFill | GoochFill | HatchFill, Field(discriminator="mode")
]

"""Output image: format, size, background, antialiasing; for SVG, paper and pen order."""

from __future__ import annotations

from typing import Annotated, Literal, Self

from pydantic import Field, model_validator

from api_schemas.base import Background, Strict

Side = Annotated[int, Field(ge=1, le=4096, description="Pixels; the service may set a lower limit.")]
Length = Annotated[float, Field(gt=0, le=100_000, description="In `output.units`.")]

PAGES_MM: dict[str, tuple[float, float]] = {"A4": (210.0, 297.0), "A3": (297.0, 420.0), "letter": (215.9, 279.4)}


class PageSize(Strict):
    """A page of any size, portrait or landscape, in ``output.units``."""

    width: Length
    height: Length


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
        "one region; lambert and gooch posterized into 8 bands; hatch: its lines, a layer of their own).",
    )
    units: Literal["px", "mm", "in"] = Field(
        "px",
        description="SVG only: the unit of the document's size, viewBox, coordinates and of `page` and "
        "`margin`: `px` (CSS pixels, 96 per inch), `mm` or `in`. Without a page the drawing keeps its "
        "`width` x `height` pixels, written in this unit (at 96 px per inch).",
    )
    page: Literal["A4", "A3", "letter"] | PageSize | None = Field(
        None,
        description="SVG only: the paper. `A4` (210 x 297 mm), `A3` (297 x 420 mm), `letter` (8.5 x 11 in), "
        "portrait, or `{width, height}` in `units`. The drawing (width x height pixels) is scaled to fit "
        "inside the margins and centred; line widths scale with it. None: the drawing's own size.",
    )
    margin: Annotated[float, Field(ge=0, le=100_000)] = Field(
        0.0, description="SVG only: blank border on every side of the page, in `units`; needs a `page`."
    )
    pen_order: Literal["none", "optimize"] = Field(
        "none",
        description="SVG only: `none`: paths in drawing order; `optimize` (for pen plotters): within "
        "each layer (one pen), paths whose ends touch (within 0.5 px of the drawing) are merged, "
        "simplified (0.1 px) and ordered, each either way round, to cut pen-up travel (greedy nearest "
        "end, then 2-opt). Layers with halos keep their far-to-near order, which the halos need.",
    )

    @model_validator(mode="after")
    def _plotter_fields(self) -> Self:
        plotter = self.units != "px" or self.page is not None or self.margin > 0 or self.pen_order != "none"
        if plotter and self.format != "svg":
            raise ValueError("units, page, margin and pen_order shape SVG output: set output.format to 'svg'")
        if self.margin > 0 and self.page is None:
            raise ValueError("margin is a border of the page: set output.page too")
        if self.page is not None:
            w, h = page_size(self.page, self.units)
            if 2 * self.margin >= min(w, h):
                raise ValueError(f"margin {self.margin:g} {self.units} leaves nothing of a "
                                 f"{w:g} x {h:g} {self.units} page")
        return self


UNITS_PER_INCH: dict[str, float] = {"px": 96.0, "mm": 25.4, "in": 1.0}


def page_size(page: Literal["A4", "A3", "letter"] | PageSize, units: str) -> tuple[float, float]:
    """(width, height) of ``page`` in ``units``."""
    if isinstance(page, PageSize):
        return page.width, page.height
    w, h = PAGES_MM[page]
    k = UNITS_PER_INCH[units] / 25.4
    return w * k, h * k

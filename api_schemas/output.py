"""Output image: format, size, background, antialiasing; for many views, their layout; for SVG,
paper and pen order."""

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


Layout = Literal["single", "sheet", "animation", "sprite"]
ProjectionMethod = Literal["first_angle", "third_angle"]

# Layout options and the layouts they apply to: set to anything but their default under
# another layout, they would be ignored, so RenderRequest refuses them.
LAYOUT_OPTIONS: dict[str, tuple[Layout, ...]] = {
    "columns": ("sheet", "sprite"), "gap": ("sheet", "sprite"), "labels": ("sheet",),
    "fps": ("animation",), "loop": ("animation",), "projection_method": ("sheet",), "iso": ("sheet",),
    "title_block": ("sheet",),
}


class TitleBlock(Strict):
    """The band under a drawing sheet: title, the shared scale, and a date if given."""

    title: Annotated[str, Field(min_length=1, max_length=80)] = Field(
        description="The drawing's title, e.g. the mesh's name."
    )
    date: Annotated[str, Field(pattern=r"^[0-9]{4}-[0-9]{2}-[0-9]{2}$")] | None = Field(
        None, description="ISO date (YYYY-MM-DD) printed in the block; none: no date (inkmesh "
        "never stamps the current date, so one request keeps giving the same bytes)."
    )


class Output(Strict):
    format: Literal["png", "svg", "webp", "apng"] = Field(
        "png", description="`png`: 8-bit RGBA raster. `svg`: vector line drawing. `webp`, `apng`: "
        "animated (lossless WebP, animated PNG), `layout = animation` only.",
    )
    width: Side = Field(800, description="Pixels, of each view when there are several.")
    height: Side = Field(800, description="Pixels, of each view when there are several.")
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

    layout: Layout | None = Field(
        None,
        description="Default: `single` for one camera, `animation` for `format` `webp` or `apng`, "
        "else `sheet` for several views. `single`: one view (`camera`). With `views`, `turntable` or "
        "`projection_method`: `sheet`: the views in a grid, one PNG or SVG (one "
        "`<g id=\"view-<name>\">` per view); `animation`: one animated image, a frame per view "
        "(`format` `webp` or `apng`); `sprite`: the views side by side in one PNG, their "
        "rectangles in the `X-Inkmesh-Sprite` response header (JSON).",
    )
    columns: Annotated[int, Field(ge=1, le=64)] | None = Field(
        None, description="Views per row (`sheet`: default the ceiling of √n; `sprite`: default all in one row)."
    )
    gap: Annotated[int, Field(ge=0, le=256)] = Field(
        0, description="Pixels of background between the tiles of a `sheet` or `sprite`."
    )
    labels: bool = Field(False, description="`sheet`: each view's name in a 20 px band under its tile.")
    fps: Annotated[int, Field(ge=1, le=60)] = Field(12, description="`animation`: frames per second.")
    loop: Annotated[int, Field(ge=0, le=65535)] = Field(
        0, description="`animation`: times the animation plays; 0 = forever."
    )
    projection_method: ProjectionMethod | None = Field(
        None,
        description="Drawing sheet (`layout = sheet`, no `views`): orthographic front (from +Z), "
        "top (from +Y) and right (from +X) views at one shared scale, arranged by first-angle "
        "(top below the front, right view left of it) or third-angle projection (top above, "
        "right view to the right). The `three_view` preset sets it.",
    )
    iso: bool = Field(False, description="Drawing sheet: add an isometric view (`view-iso`) in the free corner.")
    title_block: TitleBlock | None = Field(
        None, description="Drawing sheet: a 28 px band under the views with the title, the scale "
        "(pixels per mesh unit, the same in every view) and the date."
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

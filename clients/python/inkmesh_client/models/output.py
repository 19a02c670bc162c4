from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.output_antialias import OutputAntialias, check_output_antialias
from ..models.output_background_type_1 import (
    OutputBackgroundType1,
    check_output_background_type_1,
)
from ..models.output_format import OutputFormat, check_output_format
from ..models.output_layout_type_0 import OutputLayoutType0, check_output_layout_type_0
from ..models.output_page_type_0 import OutputPageType0, check_output_page_type_0
from ..models.output_pen_order import OutputPenOrder, check_output_pen_order
from ..models.output_projection_method_type_0 import (
    OutputProjectionMethodType0,
    check_output_projection_method_type_0,
)
from ..models.output_svg_fill import OutputSvgFill, check_output_svg_fill
from ..models.output_units import OutputUnits, check_output_units
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.page_size import PageSize
    from ..models.title_block import TitleBlock


T = TypeVar("T", bound="Output")


@_attrs_define
class Output:
    """
    Attributes:
        format_ (OutputFormat | Unset): `png`: 8-bit RGBA raster. `svg`: vector line drawing. `webp`, `apng`: animated
            (lossless WebP, animated PNG), `layout = animation` only. Default: 'png'.
        width (int | Unset): Pixels, of each view when there are several. Default: 800.
        height (int | Unset): Pixels, of each view when there are several. Default: 800.
        background (OutputBackgroundType1 | str | Unset): CSS hex color, or `transparent` for an alpha background.
            Default: '#ffffff'.
        antialias (OutputAntialias | Unset): Samples per pixel: 1 = off; 2 or 4 = MSAA where the GL context offers that
            many samples, otherwise supersampling. Default: 4.
        svg_fill (OutputSvgFill | Unset): The surface under the lines of an SVG (`format = svg` only): `none`: lines
            only (pen plotters, laser cutters); `raster`: the fill pass as an embedded PNG layer; `vector`: the fill's tone
            regions as filled vector shapes (toon bands exactly; flat as one region; lambert and gooch posterized into 8
            bands; hatch: its lines, a layer of their own). Default: 'none'.
        units (OutputUnits | Unset): SVG only: the unit of the document's size, viewBox, coordinates and of `page` and
            `margin`: `px` (CSS pixels, 96 per inch), `mm` or `in`. Without a page the drawing keeps its `width` x `height`
            pixels, written in this unit (at 96 px per inch). Default: 'px'.
        page (None | OutputPageType0 | PageSize | Unset): SVG only: the paper. `A4` (210 x 297 mm), `A3` (297 x 420 mm),
            `letter` (8.5 x 11 in), portrait, or `{width, height}` in `units`. The drawing (width x height pixels) is scaled
            to fit inside the margins and centred; line widths scale with it. None: the drawing's own size.
        margin (float | Unset): SVG only: blank border on every side of the page, in `units`; needs a `page`. Default:
            0.0.
        pen_order (OutputPenOrder | Unset): SVG only: `none`: paths in drawing order; `optimize` (for pen plotters):
            within each layer (one pen), paths whose ends touch (within 0.5 px of the drawing) are merged, simplified (0.1
            px) and ordered, each either way round, to cut pen-up travel (greedy nearest end, then 2-opt). Layers with halos
            keep their far-to-near order, which the halos need. Default: 'none'.
        layout (None | OutputLayoutType0 | Unset): Default: `single` for one camera, `animation` for `format` `webp` or
            `apng`, else `sheet` for several views. `single`: one view (`camera`). With `views`, `turntable` or
            `projection_method`: `sheet`: the views in a grid, one PNG or SVG (one `<g id="view-<name>">` per view);
            `animation`: one animated image, a frame per view (`format` `webp` or `apng`); `sprite`: the views side by side
            in one PNG, their rectangles in the `X-Inkmesh-Sprite` response header (JSON).
        columns (int | None | Unset): Views per row (`sheet`: default the ceiling of √n; `sprite`: default all in one
            row).
        gap (int | Unset): Pixels of background between the tiles of a `sheet` or `sprite`. Default: 0.
        labels (bool | Unset): `sheet`: each view's name in a 20 px band under its tile. Default: False.
        fps (int | Unset): `animation`: frames per second. Default: 12.
        loop (int | Unset): `animation`: times the animation plays; 0 = forever. Default: 0.
        projection_method (None | OutputProjectionMethodType0 | Unset): Drawing sheet (`layout = sheet`, no `views`):
            orthographic front (from +Z), top (from +Y) and right (from +X) views at one shared scale, arranged by first-
            angle (top below the front, right view left of it) or third-angle projection (top above, right view to the
            right). The `three_view` preset sets it.
        iso (bool | Unset): Drawing sheet: add an isometric view (`view-iso`) in the free corner. Default: False.
        title_block (None | TitleBlock | Unset): Drawing sheet: a 28 px band under the views with the title, the scale
            (pixels per mesh unit, the same in every view) and the date.
    """

    format_: OutputFormat | Unset = "png"
    width: int | Unset = 800
    height: int | Unset = 800
    background: OutputBackgroundType1 | str | Unset = "#ffffff"
    antialias: OutputAntialias | Unset = 4
    svg_fill: OutputSvgFill | Unset = "none"
    units: OutputUnits | Unset = "px"
    page: None | OutputPageType0 | PageSize | Unset = UNSET
    margin: float | Unset = 0.0
    pen_order: OutputPenOrder | Unset = "none"
    layout: None | OutputLayoutType0 | Unset = UNSET
    columns: int | None | Unset = UNSET
    gap: int | Unset = 0
    labels: bool | Unset = False
    fps: int | Unset = 12
    loop: int | Unset = 0
    projection_method: None | OutputProjectionMethodType0 | Unset = UNSET
    iso: bool | Unset = False
    title_block: None | TitleBlock | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.page_size import PageSize
        from ..models.title_block import TitleBlock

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

        units: str | Unset = UNSET
        if not isinstance(self.units, Unset):
            units = self.units

        page: dict[str, Any] | None | str | Unset
        if isinstance(self.page, Unset):
            page = UNSET
        elif isinstance(self.page, str):
            page = self.page
        elif isinstance(self.page, PageSize):
            page = self.page.to_dict()
        else:
            page = self.page

        margin = self.margin

        pen_order: str | Unset = UNSET
        if not isinstance(self.pen_order, Unset):
            pen_order = self.pen_order

        layout: None | str | Unset
        if isinstance(self.layout, Unset):
            layout = UNSET
        elif isinstance(self.layout, str):
            layout = self.layout
        else:
            layout = self.layout

        columns: int | None | Unset
        if isinstance(self.columns, Unset):
            columns = UNSET
        else:
            columns = self.columns

        gap = self.gap

        labels = self.labels

        fps = self.fps

        loop = self.loop

        projection_method: None | str | Unset
        if isinstance(self.projection_method, Unset):
            projection_method = UNSET
        elif isinstance(self.projection_method, str):
            projection_method = self.projection_method
        else:
            projection_method = self.projection_method

        iso = self.iso

        title_block: dict[str, Any] | None | Unset
        if isinstance(self.title_block, Unset):
            title_block = UNSET
        elif isinstance(self.title_block, TitleBlock):
            title_block = self.title_block.to_dict()
        else:
            title_block = self.title_block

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
        if units is not UNSET:
            field_dict["units"] = units
        if page is not UNSET:
            field_dict["page"] = page
        if margin is not UNSET:
            field_dict["margin"] = margin
        if pen_order is not UNSET:
            field_dict["pen_order"] = pen_order
        if layout is not UNSET:
            field_dict["layout"] = layout
        if columns is not UNSET:
            field_dict["columns"] = columns
        if gap is not UNSET:
            field_dict["gap"] = gap
        if labels is not UNSET:
            field_dict["labels"] = labels
        if fps is not UNSET:
            field_dict["fps"] = fps
        if loop is not UNSET:
            field_dict["loop"] = loop
        if projection_method is not UNSET:
            field_dict["projection_method"] = projection_method
        if iso is not UNSET:
            field_dict["iso"] = iso
        if title_block is not UNSET:
            field_dict["title_block"] = title_block

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.page_size import PageSize
        from ..models.title_block import TitleBlock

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

        _units = d.pop("units", UNSET)
        units: OutputUnits | Unset
        if isinstance(_units, Unset):
            units = UNSET
        else:
            units = check_output_units(_units)

        def _parse_page(data: object) -> None | OutputPageType0 | PageSize | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                page_type_0 = check_output_page_type_0(data)

                return page_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                page_type_1 = PageSize.from_dict(data)

                return page_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutputPageType0 | PageSize | Unset, data)

        page = _parse_page(d.pop("page", UNSET))

        margin = d.pop("margin", UNSET)

        _pen_order = d.pop("pen_order", UNSET)
        pen_order: OutputPenOrder | Unset
        if isinstance(_pen_order, Unset):
            pen_order = UNSET
        else:
            pen_order = check_output_pen_order(_pen_order)

        def _parse_layout(data: object) -> None | OutputLayoutType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                layout_type_0 = check_output_layout_type_0(data)

                return layout_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutputLayoutType0 | Unset, data)

        layout = _parse_layout(d.pop("layout", UNSET))

        def _parse_columns(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        columns = _parse_columns(d.pop("columns", UNSET))

        gap = d.pop("gap", UNSET)

        labels = d.pop("labels", UNSET)

        fps = d.pop("fps", UNSET)

        loop = d.pop("loop", UNSET)

        def _parse_projection_method(
            data: object,
        ) -> None | OutputProjectionMethodType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                projection_method_type_0 = check_output_projection_method_type_0(data)

                return projection_method_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutputProjectionMethodType0 | Unset, data)

        projection_method = _parse_projection_method(d.pop("projection_method", UNSET))

        iso = d.pop("iso", UNSET)

        def _parse_title_block(data: object) -> None | TitleBlock | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                title_block_type_0 = TitleBlock.from_dict(data)

                return title_block_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TitleBlock | Unset, data)

        title_block = _parse_title_block(d.pop("title_block", UNSET))

        output = cls(
            format_=format_,
            width=width,
            height=height,
            background=background,
            antialias=antialias,
            svg_fill=svg_fill,
            units=units,
            page=page,
            margin=margin,
            pen_order=pen_order,
            layout=layout,
            columns=columns,
            gap=gap,
            labels=labels,
            fps=fps,
            loop=loop,
            projection_method=projection_method,
            iso=iso,
            title_block=title_block,
        )

        return output

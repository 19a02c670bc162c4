"""The hatching presets: what they set, and a caller's PNG against the plotter preset."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from api_schemas.fill import HatchFill
from api_schemas.request import RenderRequest, preset_request


def test_engraving_is_object_space_hatching_under_contours_and_creases() -> None:
    r = preset_request("engraving")
    assert isinstance(r.fill, HatchFill) and r.fill.space == "object" and r.fill.cross_from == 2
    assert r.lines.silhouette.enabled and r.lines.crease.enabled and r.output.format == "png"


def test_plotter_is_lines_and_screen_hatching_on_a4_in_mm_in_pen_order() -> None:
    r = preset_request("plotter")
    assert isinstance(r.fill, HatchFill) and r.fill.space == "screen"
    o = r.output
    assert (o.format, o.svg_fill, o.units, o.page, o.pen_order) == ("svg", "vector", "mm", "A4", "optimize")


def test_plotter_preset_takes_a_custom_page_and_refuses_png() -> None:
    r = RenderRequest.model_validate({"preset": "plotter", "output": {"page": {"width": 300.0, "height": 200.0}}})
    assert r.output.page is not None and not isinstance(r.output.page, str) and r.output.page.width == 300.0
    with pytest.raises(ValidationError, match="set output.format to 'svg'"):
        RenderRequest.model_validate({"preset": "plotter", "output": {"format": "png"}})

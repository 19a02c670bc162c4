"""views / turntable / output.layout: what combines, and messages naming what to change."""

from __future__ import annotations

from typing import Any

import pytest
from pydantic import ValidationError

from api_schemas.request import RenderRequest


def message(params: dict[str, Any]) -> str:
    with pytest.raises(ValidationError) as info:
        RenderRequest.model_validate(params)
    return str(info.value)


SHEET = {"layout": "sheet"}


@pytest.mark.parametrize(("params", "words"), [
    ({"views": [{}], "turntable": {}, "output": SHEET}, "views and turntable each give the views"),
    ({"views": [{}], "camera": {"azimuth": 10}, "output": SHEET}, "camera would be ignored"),
    ({"turntable": {}, "output": {"layout": "single"}}, "set output.layout to 'sheet', 'animation' or 'sprite'"),
    ({"output": SHEET}, "give views, turntable or output.projection_method"),
    ({"views": [], "output": SHEET}, "at least 1 item"),
    ({"views": [{}] * 65, "output": SHEET}, "at most 64 items"),
    ({"views": [{"name": "a"}, {"name": "a"}], "output": SHEET}, "the name 'a' is used twice"),
    ({"views": [{"name": "Front view"}], "output": SHEET}, "should match pattern"),
    ({"views": [{"eye": [0, 0, 5], "azimuth": 3}], "output": SHEET}, "azimuth would be ignored"),
    ({"turntable": {"frames": 0}, "output": SHEET}, "greater than or equal to 1"),
    ({"turntable": {"frames": 361}, "output": SHEET}, "less than or equal to 360"),
    ({"turntable": {"elevation": 91}, "output": SHEET}, "less than or equal to 90"),
    ({"turntable": {}, "output": {"layout": "animation"}}, "'png' and output.layout 'animation' do not go together"),
    ({"output": {"format": "webp"}}, "output.layout 'animation' lays out several views"),
    ({"turntable": {}, "output": {"layout": "sheet", "format": "webp"}}, "do not go together"),
    ({"turntable": {}, "output": {"layout": "sprite", "format": "svg"}}, "sprite' is a PNG strip"),
    ({"turntable": {}, "output": {"layout": "sheet", "fps": 30}}, "output.fps would be ignored"),
    ({"turntable": {}, "output": {"layout": "animation", "format": "apng", "gap": 2}}, "output.gap would be ignored"),
    ({"turntable": {}, "output": {"layout": "sprite", "labels": True}}, "output.labels would be ignored"),
    ({"output": {"columns": 2}}, "output.columns would be ignored"),
    ({"output": {"loop": 2}}, "output.loop would be ignored"),
    ({"turntable": {}, "output": {"layout": "sheet", "iso": True}}, "set output.projection_method"),
    ({"turntable": {}, "output": {"layout": "sheet", "projection_method": "third_angle"}},
     "turntable and output.projection_method each give the views"),
    ({"preset": "three_view", "camera": {"azimuth": 1}}, "camera would be ignored"),
    ({"turntable": {}, "output": {"layout": "sheet", "title_block": {"title": "x"}}},
     "output.title_block belongs to a drawing sheet"),
    ({"preset": "three_view", "output": {"title_block": {"title": ""}}}, "at least 1 character"),
    ({"preset": "three_view", "output": {"title_block": {"title": "x", "date": "15.12.2026"}}}, "should match pattern"),
    ({"turntable": {}, "output": {"format": "webp", "title_block": {"title": "x"}}}, "output.title_block would be ignored"),
    ({"turntable": {}, "output": {"layout": "animation", "format": "webp", "fps": 0}}, "greater than or equal to 1"),
    ({"turntable": {}, "output": {"layout": "sheet", "gap": -1}}, "greater than or equal to 0"),
    ({"turntable": {}, "output": {"layout": "sheet", "projection_method": "second_angle"}}, "first_angle"),
])
def test_bad_view_requests_say_what_to_change(params: dict[str, Any], words: str) -> None:
    assert words in message(params)


@pytest.mark.parametrize("params", [
    {"views": [{"name": "a"}, {"azimuth": 90, "projection": "orthographic"}], "output": {"layout": "sheet", "gap": 3}},
    {"turntable": {"frames": 36}, "output": {"layout": "animation", "format": "webp", "fps": 24, "loop": 1}},
    {"turntable": {}, "output": {"layout": "sprite", "columns": 6}},
    {"preset": "three_view", "output": {"iso": True, "format": "svg", "labels": True}},
    {"preset": "three_view", "output": {"title_block": {"title": "spot", "date": "2026-12-15"}}},
])
def test_a_dumped_multi_view_request_validates_again(params: dict[str, Any]) -> None:
    request = RenderRequest.model_validate(params)
    assert request.multi_view
    assert RenderRequest.model_validate(request.model_dump(mode="json")) == request


def test_the_layout_follows_from_the_views_and_the_format_when_left_out() -> None:
    assert RenderRequest().layout == "single" and not RenderRequest().multi_view
    assert RenderRequest.model_validate({"turntable": {}}).layout == "sheet"
    assert RenderRequest.model_validate({"turntable": {}, "output": {"format": "apng"}}).layout == "animation"
    # a client that sends every default (format png, layout single) still gets the preset's sheet
    explicit = {"format": "png", "gap": 0, "labels": False, "fps": 12, "loop": 0, "iso": False}
    assert RenderRequest.model_validate({"preset": "three_view", "output": explicit}).layout == "sheet"


def test_the_three_view_preset_is_a_third_angle_line_drawing_sheet() -> None:
    r = RenderRequest.model_validate({"preset": "three_view"})
    assert r.layout == "sheet" and r.output.projection_method == "third_angle"
    assert r.fill.mode == "none" and r.lines.hidden.mode == "dashed" and r.views is None

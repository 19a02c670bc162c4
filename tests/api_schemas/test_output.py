"""Output schema: plotter fields only for SVG, margins that leave a page, page sizes."""

from __future__ import annotations

from typing import Any

import pytest
from pydantic import ValidationError

from api_schemas.output import PageSize, page_size
from api_schemas.request import RenderRequest


@pytest.mark.parametrize(("output", "words"), [
    ({"units": "mm"}, "set output.format to 'svg'"),
    ({"pen_order": "optimize"}, "set output.format to 'svg'"),
    ({"format": "svg", "margin": 5.0}, "margin is a border of the page: set output.page too"),
    ({"format": "svg", "units": "mm", "page": "A4", "margin": 105.0}, "leaves nothing of a 210 x 297 mm page"),
    ({"format": "svg", "page": "A5"}, "output.page"),
    ({"format": "svg", "page": {"width": 0, "height": 10}}, "output.page"),
    ({"format": "svg", "units": "cm"}, "output.units"),
    ({"format": "svg", "pen_order": "tsp"}, "output.pen_order"),
])
def test_bad_plotter_fields_are_named(output: dict[str, Any], words: str) -> None:
    with pytest.raises(ValidationError) as info:
        RenderRequest.model_validate({"output": output})
    assert words in str(info.value)


def test_named_pages_in_every_unit() -> None:
    assert page_size("A4", "mm") == pytest.approx((210, 297))
    assert page_size("letter", "in") == pytest.approx((8.5, 11))
    assert page_size("A3", "px") == pytest.approx((297 / 25.4 * 96, 420 / 25.4 * 96))
    assert page_size(PageSize(width=3, height=4), "in") == (3, 4)

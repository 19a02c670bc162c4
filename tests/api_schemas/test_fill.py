"""Fill schemas: the hatch fill's per-band lists and their messages."""

from __future__ import annotations

from typing import Any

import pytest
from pydantic import ValidationError

from api_schemas.request import RenderRequest


def _message(fill: dict[str, Any]) -> str:
    with pytest.raises(ValidationError) as info:
        RenderRequest.model_validate({"fill": {"mode": "hatch", **fill}})
    return str(info.value)


@pytest.mark.parametrize(("fill", "words"), [
    ({"bands": 3, "spacing": [4.0, 6.0]}, "spacing has 2 entries; it needs one per band (3)"),
    ({"angles": [0.0, 45.0]}, "angles has 2 entries; it needs one per band (4)"),
    ({"cross_from": 5}, "cross_from (5) is more than bands (4)"),
    ({"width": 2.0, "spacing": [2.0, 6.0, 8.0, 0.0]}, "spacing[0] = 2.0 is not more than the line width 2.0"),
    ({"bands": 9}, "fill.hatch.bands"),
    ({"space": "uv"}, "fill.hatch.space"),
    ({"spacing": [-1.0, 4.0, 4.0, 4.0]}, "fill.hatch.spacing"),
])
def test_bad_hatch_fields_are_named(fill: dict[str, Any], words: str) -> None:
    assert words in _message(fill)


def test_hatch_defaults() -> None:
    fill = RenderRequest.model_validate({"fill": {"mode": "hatch"}}).fill
    assert fill.mode == "hatch" and fill.bands == 4 and fill.space == "screen" and fill.color == "#000000"


def test_object_space_vector_hatch_is_refused_with_the_way_out() -> None:
    with pytest.raises(ValidationError, match="set fill.space to 'screen' or output.svg_fill to 'raster'"):
        RenderRequest.model_validate({"fill": {"mode": "hatch", "space": "object"},
                                      "output": {"format": "svg", "svg_fill": "vector"}})
    ok = RenderRequest.model_validate({"fill": {"mode": "hatch", "space": "object"},
                                       "output": {"format": "svg", "svg_fill": "raster"}})
    assert ok.output.svg_fill == "raster"

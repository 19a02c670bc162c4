"""Occlusion levels (hidden.levels, style_by_level) on three parallel plates seen face-on: a
line behind one, two, three of them is drawn or not exactly per ``levels``, in its level's
style, in the PNG (depth peeling) and the SVG (counting along each sample's ray) alike."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from meshgen import PLATE_STARTS, plates_obj
from oracles import project
from pydantic import ValidationError
from svg_oracles import layer_lines, layers, parse, segments

from api_schemas.presets import PRESETS
from api_schemas.request import RenderRequest

SIZE = 256
COLORS = ["#ff0000", "#00ff00", "#0000ff"]
RGB = [(255, 0, 0), (0, 255, 0), (0, 0, 255)]
# the target's bottom edge (y = 0, z = 0) behind 0..3 plates: x intervals (mesh units)
INTERVALS = [(-3.0, PLATE_STARTS[0]), (PLATE_STARTS[0], PLATE_STARTS[1]), (PLATE_STARTS[1], PLATE_STARTS[2]),
             (PLATE_STARTS[2], 3.0)]


def _params(fmt: str, **hidden: Any) -> dict[str, Any]:
    return {"output": {"format": fmt, "width": SIZE, "height": SIZE, "antialias": 1},
            "camera": {"projection": "orthographic", "azimuth": 0.0, "elevation": 0.0},
            "fill": {"mode": "flat", "color": "#ffffff"},
            "lines": {"hidden": {"mode": "faint", "width": 2.0, **hidden}}}


def _render(renderer, params: dict[str, Any]) -> Any:  # type: ignore[no-untyped-def]
    return renderer.render(renderer.load(plates_obj(), "obj"), RenderRequest.model_validate(params))


def _edge_px(prov: dict[str, Any], x0: float, x1: float) -> np.ndarray:
    """(n, 2) pixels along the bottom edge over x0..x1, 4 px clear of the plate borders."""
    a, b = project(prov, np.array([[x0, 0.0, 0.0], [x1, 0.0, 0.0]]), SIZE, SIZE)
    xs = np.arange(np.ceil(min(a[0], b[0])) + 4, np.floor(max(a[0], b[0])) - 4)
    return np.stack([xs, np.full(len(xs), a[1])], axis=1)


@pytest.mark.parametrize("levels", [1, 2, 3])
def test_png_draws_the_line_behind_up_to_levels_plates_in_each_levels_style(renderer, levels: int) -> None:  # type: ignore[no-untyped-def]
    styles = [{"mode": "faint", "color": c, "width": 2.0} for c in COLORS[:levels]]
    result = _render(renderer, _params("png", levels=levels, style_by_level=styles))
    img = result.image[..., :3].astype(int)
    for depth, (x0, x1) in enumerate(INTERVALS):
        px = _edge_px(result.provenance, x0, x1).astype(int)
        rows = [img[y - 1:y + 2, x] for x, y in px]  # the 2 px line straddles the edge's row
        if depth == 0:
            continue  # visible: black, drawn by the visible pass
        want = RGB[depth - 1] if depth <= levels else None
        for column in rows:
            hit = [tuple(c) for c in column]
            if want is None:
                assert not any(c in RGB for c in hit), (depth, hit)
            else:
                assert want in hit, (depth, hit)


@pytest.mark.parametrize("levels", [1, 2, 3])
def test_svg_layers_the_line_behind_each_number_of_plates(renderer, levels: int) -> None:  # type: ignore[no-untyped-def]
    styles = [{"mode": "faint", "color": c, "width": 2.0} for c in COLORS[:levels]]
    result = _render(renderer, _params("svg", levels=levels, style_by_level=styles))
    g = layers(parse(result.svg()))
    names = [f"hidden-{i}" for i in range(1, levels)] + [f"hidden-{levels}"]
    assert [n for n in g if n.startswith("hidden")] == names
    y = project(result.provenance, np.array([[0.0, 0.0, 0.0]]), SIZE, SIZE)[0, 1]

    def on_edge(name: str) -> np.ndarray:  # (k, 2) x ranges of the layer's pieces along the edge
        seg = segments(layer_lines(g[name]))
        flat = np.abs(seg[:, :, 1] - y).max(axis=1) < 0.5
        return np.sort(seg[flat][:, :, 0], axis=1)

    for depth, (x0, x1) in enumerate(INTERVALS[1:], start=1):
        span = np.sort(project(result.provenance, np.array([[x0, 0.0, 0.0], [x1, 0.0, 0.0]]), SIZE, SIZE)[:, 0])
        mid = span.mean()
        holders = [n for n in names if any(a < mid < b for a, b in on_edge(n))]
        if depth > levels:
            assert holders == []
            continue
        assert holders == [names[depth - 1]]
        cover = on_edge(names[depth - 1])
        inside = cover[(cover[:, 1] > span[0] + 1) & (cover[:, 0] < span[1] - 1)]
        assert np.isclose(inside.min(), span[0], atol=1.0) and np.isclose(inside.max(), span[1], atol=1.0)


def test_levels_alone_keep_the_hidden_style_and_drop_deeper_lines(renderer) -> None:  # type: ignore[no-untyped-def]
    result = _render(renderer, _params("svg", levels=2, color="#ff0000"))
    g = layers(parse(result.svg()))
    assert [n for n in g if n.startswith("hidden")] == ["hidden-1-2"]
    assert g["hidden-1-2"].get("stroke") == "#ff0000"
    xs = np.vstack(layer_lines(g["hidden-1-2"]))[:, 0]
    deep = project(result.provenance, np.array([[PLATE_STARTS[2] + 0.5, 0.0, 0.0]]), SIZE, SIZE)[0, 0]
    assert xs.max() < deep


@pytest.mark.parametrize("hidden", [{"mode": "off", "levels": 1}, {"mode": "show", "style_by_level": [{}]},
                                    {"mode": "dashed", "levels": 1, "style_by_level": [{}, {}]}])
def test_levels_need_drawn_hidden_lines_and_no_extra_styles(hidden: dict[str, Any]) -> None:
    with pytest.raises(ValidationError, match="hidden"):
        RenderRequest.model_validate({"lines": {"hidden": hidden}})


def test_blueprint_preset_is_white_on_blue_with_two_dashed_levels(renderer) -> None:  # type: ignore[no-untyped-def]
    """The preset's colors (its widths raised to 3 px so whole pixels take them)."""
    styles = [{**s, "width": 3.0} for s in PRESETS["blueprint"]["lines"]["hidden"]["style_by_level"]]
    base = _params("png")
    result = _render(renderer, {"preset": "blueprint", "output": base["output"], "camera": base["camera"],
                                "lines": {"boundary": {"width": 3.0}, "hidden": {"style_by_level": styles}}})
    img = result.image[..., :3].astype(int)
    assert tuple(img[2, 2]) == (0x1D, 0x4F, 0x91)  # the background
    levels = {d: {tuple(int(v) for v in c) for x, y in _edge_px(result.provenance, *INTERVALS[d]).astype(int)
                  for c in img[y - 1:y + 2, x]} for d in (0, 1, 2, 3)}
    assert (255, 255, 255) in levels[0]  # visible: white
    assert (0xDC, 0xE8, 0xFF) in levels[1] and (0x8F, 0xB2, 0xE8) in levels[2]  # the two levels' colors
    assert levels[3] == {(0x1D, 0x4F, 0x91)}  # three plates deep: not drawn

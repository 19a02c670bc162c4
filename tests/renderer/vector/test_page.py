"""Plotter output: physical size and viewBox match the page, the drawing fits inside the
margins and is centred, widths scale with it, layers stay layers, and pen order cuts the
pen-up travel computed here from the written paths."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from meshgen import cube_obj, uv_sphere_obj
from svg_oracles import layer_lines, layers, parse

from api_schemas.request import RenderRequest

BASE = {"camera": {"azimuth": 35.0, "elevation": 25.0}}


def _svg(renderer, data: bytes, **output: Any) -> bytes:  # type: ignore[no-untyped-def]
    prepared = renderer.load(data, "obj")
    request = RenderRequest.model_validate({**BASE, "output": {"format": "svg", "width": 400, "height": 300, **output}})
    svg: bytes = renderer.render(prepared, request).svg()
    return svg


def _travel(svg: bytes) -> tuple[float, dict[str, int]]:
    """Sum over layers of the gaps between consecutive paths, and the paths per layer."""
    total, counts = 0.0, {}
    for name, g in layers(parse(svg)).items():
        lines = layer_lines(g)
        counts[name] = len(lines)
        total += sum(float(np.hypot(*(b[0] - a[-1]))) for a, b in zip(lines[:-1], lines[1:], strict=True))
    return total, counts


def _all_points(svg: bytes) -> np.ndarray:
    return np.vstack([p for g in layers(parse(svg)).values() for p in layer_lines(g)])


@pytest.mark.parametrize(("output", "size", "view"), [
    ({"units": "mm", "page": "A4"}, ("210mm", "297mm"), "0 0 210 297"),
    ({"units": "mm", "page": "A3"}, ("297mm", "420mm"), "0 0 297 420"),
    ({"units": "in", "page": "letter"}, ("8.5in", "11in"), "0 0 8.5 11"),
    ({"units": "mm", "page": {"width": 300.0, "height": 200.0}}, ("300mm", "200mm"), "0 0 300 200"),
    ({"units": "in"}, ("4.1667in", "3.125in"), "0 0 4.1667 3.125"),  # 400 x 300 px at 96 per inch
    ({"units": "px", "page": "A4"}, ("793.7", "1122.52"), "0 0 793.7 1122.52"),
])
def test_physical_size_and_viewbox_match_the_page(renderer, output: dict[str, Any], size: tuple[str, str],
                                                  view: str) -> None:  # type: ignore[no-untyped-def]
    root = parse(_svg(renderer, cube_obj(2.0), **output))
    assert (root.get("width"), root.get("height")) == size and root.get("viewBox") == view


def test_the_drawing_fits_inside_the_margin_centred_with_widths_scaled(renderer) -> None:  # type: ignore[no-untyped-def]
    plain = _svg(renderer, cube_obj(2.0))
    paper = _svg(renderer, cube_obj(2.0), units="mm", page="A4", margin=20.0)
    scale = (210 - 40) / 400  # the 400 x 300 px drawing fills the width between the margins
    top = (297 - 300 * scale) / 2
    np.testing.assert_allclose(_all_points(paper), _all_points(plain) * scale + [20.0, top], atol=2e-3)
    widths = {n: float(g.get("stroke-width", 0)) for n, g in layers(parse(paper)).items()}
    plain_widths = {n: float(g.get("stroke-width", 0)) for n, g in layers(parse(plain)).items()}
    assert widths == pytest.approx({n: w * scale for n, w in plain_widths.items()}, abs=1e-3)


def test_pen_order_cuts_travel_and_keeps_the_layers(renderer, meshes_dir: Path) -> None:  # type: ignore[no-untyped-def]
    data = (meshes_dir / "stanford-bunny.obj").read_bytes()
    none = _svg(renderer, data, units="mm", page="A4", margin=10.0)
    best = _svg(renderer, data, units="mm", page="A4", margin=10.0, pen_order="optimize")
    (t0, c0), (t1, c1) = _travel(none), _travel(best)
    assert c0.keys() == c1.keys() and all(0 < c1[k] <= c0[k] for k in c0 if c0[k])
    assert t1 < 0.5 * t0
    # the same ink: total path length within 0.5 % (merges join ends closer than 0.5 px)
    length = [sum(float(np.hypot(*np.diff(p, axis=0).T).sum()) for g in layers(parse(s)).values()
                  for p in layer_lines(g)) for s in (none, best)]
    assert length[1] == pytest.approx(length[0], rel=5e-3)


def test_a_hatched_sphere_keeps_its_hatch_layer_under_pen_order(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load(uv_sphere_obj(24, 48), "obj")
    params = {"fill": {"mode": "hatch"}, "output": {"format": "svg", "width": 256, "height": 256,
                                                     "svg_fill": "vector", "pen_order": "optimize"}}
    svg = renderer.render(prepared, RenderRequest.model_validate(params)).svg()
    plain = renderer.render(prepared, RenderRequest.model_validate(
        {**params, "output": {**params["output"], "pen_order": "none"}})).svg()
    assert list(layers(parse(svg))) == list(layers(parse(plain)))
    assert _travel(svg)[0] < _travel(plain)[0]


@pytest.mark.parametrize("change", [{"units": "mm"}, {"page": "A4"}, {"page": "A4", "margin": 5.0},
                                    {"pen_order": "optimize"}])
def test_every_plotter_field_changes_the_svg(renderer, change: dict[str, Any]) -> None:  # type: ignore[no-untyped-def]
    base = {"page": "A4"} if "margin" in change else {}
    assert _svg(renderer, cube_obj(2.0), **base) != _svg(renderer, cube_obj(2.0), **change)


def test_default_svg_is_unchanged_by_the_page_step(renderer) -> None:  # type: ignore[no-untyped-def]
    root = parse(_svg(renderer, cube_obj(2.0)))
    assert (root.get("width"), root.get("height"), root.get("viewBox")) == ("400", "300", "0 0 400 300")


def test_the_plotter_preset_draws_hatch_and_lines_on_a4(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load(uv_sphere_obj(24, 48), "obj")
    svg = renderer.render(prepared, RenderRequest.model_validate({"preset": "plotter"})).svg()
    root = parse(svg)
    assert (root.get("width"), root.get("height")) == ("210mm", "297mm")
    g = layers(root)
    assert "hatch" in g and "silhouette" in g and len(layer_lines(g["hatch"])) > 20
    x, y = _all_points(svg).T
    assert x.min() >= 15 - 1e-3 and x.max() <= 195 + 1e-3 and y.min() >= 15 - 1e-3 and y.max() <= 282 + 1e-3

"""Stroke styles (lines.<type>.stroke): each parameter on a straight stroke measured from the
outline geometry, the same area as triangles (PNG) and outlines (SVG), and the PNG and the
SVG of one styled request agreeing (line IoU)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from oracles import dark
from pydantic import ValidationError
from svg_oracles import layers, parse, rasterise

from api_schemas.lines import StrokeStyle
from api_schemas.request import RenderRequest
from renderer.vector.polylines import Polylines
from renderer.vector.strokes import style_strokes

W = 4.0


def _line(length: float = 100.0) -> Polylines:
    """One stroke from (0, 50) to (length, 50), NDC depth 0 -> 1 along it."""
    pts = np.array([[0.0, 50.0, 0.0], [length, 50.0, 1.0]])
    return Polylines(pts, np.array([0, 2]), np.array([False]))


def _style(**kw: Any) -> StrokeStyle:
    return StrokeStyle.model_validate(kw)


def _area(ring: np.ndarray) -> float:
    x, y = ring[:, 0], ring[:, 1]
    return float(abs(np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1])) / 2)


def _triangle_area(tri: np.ndarray) -> float:
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    return float(np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])).sum() / 2)


def _rings(o: Any) -> list[np.ndarray]:
    return [o.outline.points[a:b, :2] for a, b in zip(o.outline.offsets[:-1], o.outline.offsets[1:], strict=True)]


@pytest.mark.parametrize("caps, reach", [("round", W / 2), ("square", W / 2), ("butt", 0.0)])
def test_caps_reach_past_the_ends_and_triangles_cover_the_outline(caps: str, reach: float) -> None:
    o = style_strokes(_line(), _style(caps=caps), W, (0.0, 1.0))
    ring = _rings(o)[0]
    assert np.isclose(ring[:, 0].min(), -reach, atol=1e-6) and np.isclose(ring[:, 0].max(), 100 + reach, atol=1e-6)
    assert np.allclose([ring[:, 1].min(), ring[:, 1].max()], [50 - W / 2, 50 + W / 2])
    cap_area = {"round": np.pi * (W / 2) ** 2 * np.sin(np.pi / 8) / (np.pi / 8), "square": 2 * W * W / 2, "butt": 0.0}
    assert np.isclose(_area(ring), 100 * W + cap_area[caps], rtol=1e-3)
    assert np.isclose(_triangle_area(o.triangles), _area(ring), rtol=1e-6)  # PNG draws the SVG's area
    assert o.constant


def test_taper_takes_the_width_to_zero_over_its_pixels() -> None:
    o = style_strokes(_line(), _style(taper={"start": 20, "end": 40}), W, (0.0, 1.0))
    x, w = o.centre.points[:, 0], o.width
    assert np.isclose(w[x == 0], 0).all() and np.isclose(w[x == 100], 0).all()
    assert np.allclose(w[(x >= 20) & (x <= 60)], W)
    assert np.allclose(w[x < 20], W * x[x < 20] / 20) and np.allclose(w[x > 60], W * (100 - x[x > 60]) / 40)
    assert not o.constant


def test_thickness_by_depth_runs_from_near_to_far() -> None:
    o = style_strokes(_line(), _style(thickness_by_depth={"near": 2.0, "far": 0.5}), W, (0.0, 1.0))
    z, w = o.centre.points[:, 2], o.width
    assert np.allclose(w, W * (2.0 + (0.5 - 2.0) * z))


def test_dash_pattern_is_laid_along_the_stroke() -> None:
    o = style_strokes(_line(), _style(dash=[10.0, 5.0], caps="butt"), W, (0.0, 1.0))
    starts = o.centre.points[o.centre.offsets[:-1], 0]
    ends = o.centre.points[o.centre.offsets[1:] - 1, 0]
    assert np.allclose(starts, np.arange(0, 100, 15), atol=1.0)  # one dash every 15 px
    assert np.all(ends - starts <= 10.0 + 1e-9) and np.all(ends - starts >= 9.0 - 1e-9)


def test_sketch_draws_bounded_deterministic_passes() -> None:
    one = style_strokes(_line(), _style(sketch={"amplitude": 2.0, "wavelength": 30.0, "passes": 3, "seed": 7}), W, (0, 1))
    again = style_strokes(_line(), _style(sketch={"amplitude": 2.0, "wavelength": 30.0, "passes": 3, "seed": 7}), W, (0, 1))
    other = style_strokes(_line(), _style(sketch={"amplitude": 2.0, "wavelength": 30.0, "passes": 3, "seed": 8}), W, (0, 1))
    assert len(one.centre) == 3
    y = one.centre.points[:, 1] - 50
    assert np.abs(y).max() <= 2.0 + 1e-9 and np.abs(y).max() > 0.5  # offset, within the amplitude
    assert np.array_equal(one.centre.points, again.centre.points)
    assert not np.allclose(one.centre.points, other.centre.points)


def test_no_strokes_and_all_dashed_away_give_empty_outlines() -> None:
    assert len(style_strokes(Polylines.empty(), _style(taper={"start": 5}), W, (0, 1)).triangles) == 0
    short = style_strokes(_line(0.5), _style(dash=[0.1, 50.0]), W, (0, 1))
    assert len(short.outline) <= 1


BUNNY = "stanford-bunny.obj"


def _bunny(renderer, meshes_dir, stroke: dict[str, Any], fmt: str) -> Any:  # type: ignore[no-untyped-def]
    prepared = renderer.load((meshes_dir / BUNNY).read_bytes(), BUNNY)
    params = {"output": {"format": fmt, "width": 256, "height": 256, "antialias": 4},
              "fill": {"mode": "flat", "color": "#ffffff"},
              "lines": {"crease": {"enabled": False}, "boundary": {"enabled": False},
                        "silhouette": {"method": "smooth", "width": 3.0, "stroke": stroke}}}
    return renderer.render(prepared, RenderRequest.model_validate(params))


@pytest.mark.parametrize("stroke", [
    {"taper": {"start": 20, "end": 20}, "thickness_by_depth": {"near": 1.5, "far": 0.6}},
    {"dash": [10, 5], "caps": "square"},
    {"sketch": {"amplitude": 1.5, "wavelength": 40, "passes": 2, "seed": 3}},
], ids=["ink", "dash", "sketch"])
def test_png_and_svg_of_a_styled_request_agree(renderer, meshes_dir, stroke) -> None:  # type: ignore[no-untyped-def]
    # line mask: pixels at least ~40 % inked. (At 50 % a 4-sample MSAA pixel and cairo's exact
    # coverage round to either side of 128; the 3 px lines are mostly edge pixels.)
    png = dark(_bunny(renderer, meshes_dir, stroke, "png").image, 160)
    svg = dark(rasterise(_bunny(renderer, meshes_dir, stroke, "svg").svg()), 160)
    iou = (png & svg).sum() / (png | svg).sum()
    assert iou >= 0.9, iou


def test_opacity_blends_in_both_outputs(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    solid = _bunny(renderer, meshes_dir, {}, "png").image[..., :3].min(axis=-1).astype(int)
    faint = _bunny(renderer, meshes_dir, {"opacity": 0.5}, "png").image[..., :3].min(axis=-1).astype(int)
    core = solid == 0
    # black at half opacity on white: mostly 128, darker where strokes overlap (caps, tight
    # turns: blended twice, as the SVG's paths are), never lighter
    assert core.sum() > 50 and abs(np.median(faint[core]) - 128) <= 3 and faint[core].max() <= 131
    g = layers(parse(_bunny(renderer, meshes_dir, {"opacity": 0.5}, "svg").svg()))["silhouette"]
    assert g.get("stroke-opacity") == "0.502"  # 128 / 255


@pytest.mark.parametrize("lines", [
    {"silhouette": {"method": "texture", "stroke": {}}},
    {"crease": {"stroke": {}}, "halo": {"width": 2}},
    {"wireframe": {"enabled": True, "method": "stencil", "stroke": {}}},
])
def test_strokes_need_edge_lines_and_no_halo(lines: dict[str, Any]) -> None:
    with pytest.raises(ValidationError, match="stroke"):
        RenderRequest.model_validate({"lines": lines})


def test_ink_and_sketch_presets_style_their_strokes(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load((meshes_dir / BUNNY).read_bytes(), BUNNY)

    def silhouette(preset: str, **lines: Any) -> Any:
        params = {"preset": preset, "output": {"format": "svg", "width": 256, "height": 256}, "lines": lines}
        return layers(parse(renderer.render(prepared, RenderRequest.model_validate(params)).svg()))["silhouette"]

    ink = silhouette("ink")
    assert ink.get("stroke") == "none" and ink.get("fill") == "#000000"  # variable widths: filled outlines
    sketch = silhouette("sketch")
    plain = silhouette("sketch", silhouette={"stroke": {"sketch": None}})
    assert len(list(sketch)) == 3 * len(list(plain))  # three passes per stroke

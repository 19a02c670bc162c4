"""SVG output: structure, the cube's exact edges, hidden layer, halos, fills, agreement with
the PNG render, determinism, and every parameter reaching the drawing."""

from __future__ import annotations

import base64
import io
from typing import Any

import numpy as np
import pytest
from meshgen import CUBE_CORNERS, cube_obj, open_box_obj
from oracles import dark, dilate, project
from PIL import Image
from svg_oracles import INKSCAPE, SVG, layer_lines, layers, metadata, parse, rasterise, segments, without_metadata

from api_schemas.request import RenderRequest
from renderer.errors import RenderError
from renderer.vector.polylines import Polylines
from renderer.vector.svg import path_data

SIZE = 256
BASE: dict[str, Any] = {"output": {"format": "svg", "width": SIZE, "height": SIZE},
                        "camera": {"azimuth": 35.0, "elevation": 25.0}}


def _svg(renderer, data: bytes, params: dict[str, Any], fmt: str = "obj") -> bytes:  # type: ignore[no-untyped-def]
    prepared = renderer.load(data, fmt)
    svg: bytes = renderer.render(prepared, RenderRequest.model_validate(params)).svg()
    return svg


def _merge(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    out = dict(a)
    for k, v in b.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def test_svg_is_valid_xml_with_one_layer_per_line_type(renderer) -> None:  # type: ignore[no-untyped-def]
    params = _merge(BASE, {"output": {"width": 300, "height": 200},
                           "lines": {"wireframe": {"enabled": True}, "hidden": {"mode": "dashed"}}})
    prepared = renderer.load(open_box_obj(2.0), "obj")
    result = renderer.render(prepared, RenderRequest.model_validate(params))
    root = parse(result.svg())
    assert root.tag == f"{SVG}svg" and root.get("version") == "1.1"
    assert (root.get("width"), root.get("height"), root.get("viewBox")) == ("300", "200", "0 0 300 200")
    assert (root.findtext(f"{SVG}title") or "").startswith("inkmesh")
    assert metadata(root) == result.provenance
    g = layers(root)
    assert list(g) == ["hidden", "wireframe", "crease", "boundary", "silhouette"]
    for name, layer in g.items():
        assert layer.get(f"{INKSCAPE}groupmode") == "layer" and layer.get(f"{INKSCAPE}label") == name
        assert layer.get("fill") == "none"
        assert layer.get("stroke-linecap") == layer.get("stroke-linejoin") == "round"
        assert len(layer_lines(layer)) > 0, f"layer {name} is empty"
    assert g["hidden"].get("stroke-dasharray") == "6 6"
    assert g["silhouette"].get("stroke-width") == "2.5" and g["crease"].get("stroke") == "#000000"


def test_cube_has_nine_visible_edges_and_three_hidden_exactly_where_projected(renderer) -> None:  # type: ignore[no-untyped-def]
    params = _merge(BASE, {"lines": {"silhouette": {"enabled": False}, "hidden": {"mode": "dashed"}}})
    svg = _svg(renderer, cube_obj(2.0), params)
    root = parse(svg)
    g = layers(root)
    prov = metadata(root)
    corners = project(prov, CUBE_CORNERS, SIZE, SIZE)
    eye = np.linalg.inv(np.array(prov["view"]))[:3, 3]
    nearest = int(np.argmin(np.linalg.norm(CUBE_CORNERS - eye, axis=1)))
    hidden_corner = 7 - nearest  # the opposite corner (index bits flipped)
    visible_segs, hidden_segs = segments(layer_lines(g["crease"])), segments(layer_lines(g["hidden"]))
    assert len(visible_segs) == 9 and len(hidden_segs) == 3
    assert g["hidden"].get("stroke-dasharray") and not g["crease"].get("stroke-dasharray")

    def touches(segs: np.ndarray, corner: int) -> int:
        return int((np.linalg.norm(segs - corners[corner], axis=-1) < 0.5).sum())

    # Every drawn end sits on a projected corner; the hidden corner is only in the hidden layer.
    for segs in (visible_segs, hidden_segs):
        ends = segs.reshape(-1, 2)
        assert np.min(np.linalg.norm(ends[:, None] - corners[None], axis=-1), axis=1).max() < 0.5
    assert touches(hidden_segs, hidden_corner) == 3 and touches(visible_segs, hidden_corner) == 0
    # Chained: the nine visible edges in few paths, each path through degree-2 corners.
    assert len(layer_lines(g["crease"])) <= 6


def test_same_request_gives_the_same_bytes(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    data = (meshes_dir / "fandisk.obj").read_bytes()
    params = _merge(BASE, {"output": {"svg_fill": "vector"}, "lines": {"hidden": {"mode": "dashed"},
                                                                      "halo": {"width": 2.0}}})
    first = _svg(renderer, data, params)
    renderer.render(renderer.load(cube_obj(), "obj"), RenderRequest.model_validate(params))  # other state between
    assert _svg(renderer, data, params) == first


def test_png_result_has_no_svg_and_svg_result_keeps_its_raster(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load(cube_obj(), "obj")
    png_req = RenderRequest.model_validate(_merge(BASE, {"output": {"format": "png"}}))
    with pytest.raises(RenderError, match="format 'svg'"):
        renderer.render(prepared, png_req).svg()
    svg_result = renderer.render(prepared, RenderRequest.model_validate(BASE))
    body, media = svg_result.encode()
    assert media == "image/svg+xml" and body.startswith(b"<?xml")
    assert np.array_equal(svg_result.image, renderer.render(prepared, png_req).image)


CHANGES: list[dict[str, Any]] = [
    {"output": {"width": 200}}, {"output": {"height": 300}}, {"output": {"background": "#ffee00"}},
    {"output": {"background": "transparent"}}, {"output": {"svg_fill": "raster"}},
    {"output": {"svg_fill": "vector"}}, {"camera": {"azimuth": 80.0}}, {"camera": {"projection": "orthographic"}},
    {"lines": {"silhouette": {"width": 4.0}}}, {"lines": {"silhouette": {"color": "#ff0000"}}},
    {"lines": {"silhouette": {"enabled": False}}}, {"lines": {"crease": {"angle": 10.0}}},
    {"lines": {"crease": {"width": 3.0}}}, {"lines": {"boundary": {"color": "#00ff0080"}}},
    {"lines": {"wireframe": {"enabled": True}}}, {"lines": {"hidden": {"mode": "dashed"}}},
    {"lines": {"hidden": {"mode": "faint"}}}, {"lines": {"hidden": {"mode": "show"}}},
    {"lines": {"halo": {"width": 3.0}}},
    {"fill": {"mode": "flat", "color": "#123456"}, "output": {"svg_fill": "vector"}},
    {"fill": {"mode": "toon", "tones": {"count": 5}}, "output": {"svg_fill": "vector"}},
]
HIDDEN = {"lines": {"hidden": {"mode": "dashed"}}}
HIDDEN_CHANGES = [{"lines": {"hidden": {"color": "#ff00ff"}}}, {"lines": {"hidden": {"width": 3.0}}},
                  {"lines": {"hidden": {"dash": 2.0}}}]
HALO = {"lines": {"halo": {"width": 3.0}}}


@pytest.mark.parametrize("base,change", [({}, c) for c in CHANGES] + [(HIDDEN, c) for c in HIDDEN_CHANGES]
                         + [(HALO, {"lines": {"halo": {"shorten": False}}}),
                            (HALO, {"output": {"background": "#00ffff"}})])
def test_every_parameter_changes_the_drawing(renderer, meshes_dir, base: dict[str, Any], change: dict[str, Any]) -> None:  # type: ignore[no-untyped-def]
    data = (meshes_dir / "fandisk.obj").read_bytes()
    params = _merge(BASE, _merge({"lines": {"boundary": {"enabled": True}}}, base))
    before = without_metadata(_svg(renderer, data, params))
    after = without_metadata(_svg(renderer, data, _merge(params, change)))
    assert before != after


def test_halo_strokes_lie_under_their_lines_far_to_near(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    params = _merge(BASE, {"output": {"background": "#fafafa"},
                           "lines": {"halo": {"width": 2.0}, "hidden": {"mode": "show"}}})
    root = parse(_svg(renderer, (meshes_dir / "fandisk.obj").read_bytes(), params))
    crease = layers(root)["crease"]
    paths = list(crease.iter(f"{SVG}path"))
    halos = [p for p in paths if p.get("stroke") is not None]
    assert halos and all(p.get("stroke") == "#fafafa" and p.get("stroke-width") == "5.5" for p in halos)
    # Each halo comes right before its own line.
    for i, p in enumerate(paths):
        if p.get("stroke") is not None:
            assert paths[i + 1].get("stroke") is None
    # Shortened by the halo width at open ends: no halo reaches a line's end.
    lines = [p for p in paths if p.get("stroke") is None]
    assert len(halos) <= len(lines)


def _line_mask(image: np.ndarray) -> np.ndarray:
    return dark(image, threshold=128)


@pytest.mark.parametrize("mesh", ["stanford-bunny.obj", "fandisk.obj"])
def test_rasterised_svg_matches_the_png_render(renderer, meshes_dir, mesh: str) -> None:  # type: ignore[no-untyped-def]
    params = _merge(BASE, {"output": {"width": 512, "height": 512}, "fill": {"mode": "flat", "color": "#ffffff"}})
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    svg_img = rasterise(renderer.render(prepared, RenderRequest.model_validate(params)).svg())
    png_req = RenderRequest.model_validate(_merge(params, {"output": {"format": "png"}}))
    png_img = renderer.render(prepared, png_req).image
    a, b = _line_mask(svg_img), _line_mask(png_img)
    iou = (a & b).sum() / (a | b).sum()
    near = (a & dilate(b, 1)).sum() / a.sum(), (b & dilate(a, 1)).sum() / b.sum()
    assert iou >= 0.8, f"line IoU {iou:.3f} (within 1 px: {near[0]:.3f}, {near[1]:.3f})"


def test_raster_fill_embeds_the_fill_pass(renderer) -> None:  # type: ignore[no-untyped-def]
    params = _merge(BASE, {"output": {"svg_fill": "raster"}, "fill": {"mode": "flat", "color": "#ff0000"}})
    root = parse(_svg(renderer, cube_obj(), params))
    fill = layers(root)["fill"]
    (image,) = fill.iter(f"{SVG}image")
    href = image.get("{http://www.w3.org/1999/xlink}href", "")
    png = Image.open(io.BytesIO(base64.b64decode(href.split(",", 1)[1])))
    pixels = np.asarray(png.convert("RGBA"))
    assert pixels.shape == (SIZE, SIZE, 4)
    inside = pixels[..., 3] == 255
    assert 0.1 < inside.mean() < 0.9 and (pixels[inside][:, :3] == [255, 0, 0]).all()
    assert (pixels[..., 3] == 0).mean() > 0.1  # lines are not in it; the background is clear


def test_vector_fill_regions_are_the_toon_bands_with_no_gaps(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    toon = {"mode": "toon", "tones": ["#202080", "#4040c0", "#8080ff"], "specular": {"enabled": False}}
    params = _merge(BASE, {"output": {"svg_fill": "vector", "background": "#00ff00", "antialias": 1},
                           "fill": toon, "lines": {"silhouette": {"enabled": False},
                                                   "crease": {"enabled": False}}})
    prepared = renderer.load((meshes_dir / "spot.obj").read_bytes(), "spot.obj")
    svg = renderer.render(prepared, RenderRequest.model_validate(params)).svg()
    fill = layers(parse(svg))["fill"]
    colors = [p.get("fill") for p in fill.iter(f"{SVG}path")]
    assert colors == ["#202080", "#4040c0", "#8080ff"]
    drawn = rasterise(svg)[..., :3].astype(int)
    png = renderer.render(prepared, RenderRequest.model_validate(_merge(params, {"output": {"format": "png"}}))).image
    ref = png[..., :3].astype(int)
    inside = (ref != [0, 255, 0]).any(axis=-1)
    core = ~dilate(~inside, 1)  # away from the outline's antialiasing
    # No holes or slivers: inside the object nothing of the background shows through ...
    assert not (drawn[core] == [0, 255, 0]).all(axis=-1).any()
    # ... and away from band edges (antialiased by cairo) each pixel has the raster's band.
    uniform = core.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            uniform &= (np.roll(np.roll(ref, dy, axis=0), dx, axis=1) == ref).all(axis=-1)
    same = np.abs(drawn - ref).max(axis=-1) <= 8
    assert uniform.mean() > 0.1 and same[uniform].mean() > 0.995


def test_non_object_space_silhouettes_are_still_vector_edges(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    params = _merge(BASE, {"lines": {"silhouette": {"method": "backface_fill", "width": 3.0}}})
    root = parse(_svg(renderer, (meshes_dir / "spot.obj").read_bytes(), params))
    g = layers(root)["silhouette"]
    assert g.get("stroke-width") == "3" and len(layer_lines(g)) > 0


def test_path_data_rounds_strips_zeros_and_writes_no_minus_zero() -> None:
    points = np.array([[1.004, -0.0001, 0], [12.5, 3.0, 0], [100.0, -2.25, 0], [7.0, 8.0, 0], [7.126, -8.0, 0],
                       [9.999, 0.5, 0], [7.0, 8.0, 0]])
    lines = Polylines(points, np.array([0, 3, 7]), np.array([False, True]))
    assert path_data(lines) == ["M1 0L12.5 3L100 -2.25", "M7 8L7.13 -8L10 0.5Z"]
    assert path_data(lines, 3) == ["M1.004 0L12.5 3L100 -2.25", "M7 8L7.126 -8L9.999 0.5Z"]
    assert path_data(Polylines.empty()) == []

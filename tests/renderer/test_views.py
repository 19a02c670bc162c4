"""Many views in one request: sheets (PNG, SVG), animations, sprites, drawing sheets.

Oracles: every tile of a gap-0, unlabelled sheet is the single render of its camera, pixel
for pixel; a turntable's frames sit at the azimuths asked (sprite sidecar); an animation's
frames decode to the renders; a drawing sheet's views line up along the projection axes.
"""

from __future__ import annotations

import io
import json
from typing import Any
from xml.etree import ElementTree

import numpy as np
import pytest
import trimesh
from meshgen import cube_obj, export_bytes
from PIL import Image

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.errors import RenderError
from renderer.prepared import PreparedMesh
from renderer.raster.png import read_png_text
from renderer.views import SPRITE_HEADER, ViewsResult

SVG = "{http://www.w3.org/2000/svg}"
SMALL = {"width": 64, "height": 48, "antialias": 1}


@pytest.fixture
def suzanne(renderer: Renderer, meshes_dir: Any) -> PreparedMesh:
    return renderer.load((meshes_dir / "suzanne.obj").read_bytes(), "suzanne.obj")


def views(renderer: Renderer, prepared: PreparedMesh, params: dict[str, Any]) -> ViewsResult:
    return renderer.render_views(prepared, RenderRequest.model_validate(params))


def decode(data: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGBA"))


def single(renderer: Renderer, prepared: PreparedMesh, camera: dict[str, Any], **params: Any) -> np.ndarray:
    request = RenderRequest.model_validate({"camera": camera, "output": SMALL, **params})
    return renderer.render(prepared, request).image


CAMERAS = [{"azimuth": 0.0}, {"azimuth": 90.0, "elevation": -30.0}, {"projection": "orthographic"},
           {"eye": [0.5, 4.0, 3.0]}, {"azimuth": -120.0, "fov": 60.0}]


def test_every_tile_of_a_sheet_is_the_single_render_of_its_camera(renderer: Renderer, suzanne: PreparedMesh) -> None:
    result = views(renderer, suzanne, {"views": CAMERAS, "output": {**SMALL, "layout": "sheet"},
                                       "preset": "technical"})
    data, media = result.encode()
    sheet = decode(data)
    assert media == "image/png" and sheet.shape == (2 * 48, 3 * 64, 4)  # ⌈√5⌉ = 3 columns
    for tile, camera in zip(result.layout.tiles, CAMERAS, strict=True):
        expected = single(renderer, suzanne, camera, preset="technical")
        np.testing.assert_array_equal(sheet[tile.y:tile.y + 48, tile.x:tile.x + 64], expected)
    assert (sheet[48:, 128:] == 255).all(), "the empty cell is background"
    meta = json.loads(read_png_text(data)["inkmesh"])
    assert [v["name"] for v in meta["views"]] == ["0", "1", "2", "3", "4"]
    assert RenderRequest.model_validate(meta["request"]) == result.request


def test_columns_gap_and_labels_change_the_sheet(renderer: Renderer, suzanne: PreparedMesh) -> None:
    base = {"views": CAMERAS[:3], "output": {**SMALL, "layout": "sheet"}}
    plain = decode(views(renderer, suzanne, base).encode()[0])
    strip = decode(views(renderer, suzanne, {**base, "output": {**base["output"], "columns": 3}}).encode()[0])
    gapped = views(renderer, suzanne, {**base, "output": {**base["output"], "gap": 7, "background": "#ff0000"}})
    labelled = decode(views(renderer, suzanne, {**base, "output": {**base["output"], "labels": True}}).encode()[0])
    assert plain.shape[:2] == (96, 128) and strip.shape[:2] == (48, 192)
    g = decode(gapped.encode()[0])
    assert g.shape[:2] == (96 + 7, 128 + 7) and (g[48:55, :, :3] == [255, 0, 0]).all()
    assert [(t.x, t.y) for t in gapped.layout.tiles] == [(0, 0), (71, 0), (0, 55)]
    assert labelled.shape[:2] == (2 * (48 + 20), 128)
    band = labelled[48:68, :64, :3]
    assert (band < 128).any(), "the label is drawn in the band under the tile"
    np.testing.assert_array_equal(labelled[:48, :64], plain[:48, :64])


def test_a_transparent_sheet_keeps_alpha_zero_between_tiles(renderer: Renderer, suzanne: PreparedMesh) -> None:
    out = {**SMALL, "layout": "sheet", "gap": 4, "background": "transparent"}
    sheet = decode(views(renderer, suzanne, {"views": CAMERAS[:2], "output": out}).encode()[0])
    assert sheet.shape[:2] == (48, 132) and (sheet[:, 64:68, 3] == 0).all()


def test_a_36_frame_turntable_sprite_names_each_frame_and_its_azimuth(renderer: Renderer, suzanne: PreparedMesh) -> None:
    out = {"width": 32, "height": 32, "antialias": 1, "layout": "sprite"}
    result = views(renderer, suzanne, {"turntable": {"frames": 36, "elevation": 15.0, "start_azimuth": 5.0},
                                       "output": out})
    data, media = result.encode()
    sidecar = json.loads(result.headers[SPRITE_HEADER])
    frames = sidecar["frames"]
    assert media == "image/png" and len(frames) == 36
    assert [f["camera"]["azimuth"] for f in frames] == pytest.approx([5.0 + 10 * i for i in range(36)])
    assert {f["camera"]["elevation"] for f in frames} == {15.0}
    strip = decode(data)
    assert strip.shape[:2] == (sidecar["height"], sidecar["width"]) == (32, 36 * 32)
    assert [(f["x"], f["y"], f["width"], f["height"]) for f in frames[:2]] == [(0, 0, 32, 32), (32, 0, 32, 32)]
    f = frames[9]
    expected = single(renderer, suzanne, {"azimuth": 95.0, "elevation": 15.0}, output=out | {"layout": "single"})
    np.testing.assert_array_equal(strip[f["y"]:f["y"] + 32, f["x"]:f["x"] + 32], expected)
    # the PNG's own provenance has each frame's matrices
    meta = json.loads(read_png_text(data)["inkmesh"])
    assert len(meta["views"]) == 36 and len(meta["views"][0]["view"]) == 4


def test_turntable_azimuths_wrap_past_360(renderer: Renderer, suzanne: PreparedMesh) -> None:
    result = views(renderer, suzanne, {"turntable": {"frames": 4, "start_azimuth": 300.0},
                                       "output": {**SMALL, "layout": "sprite"}})
    assert [s.camera.azimuth for s in result.specs] == [300.0, 30.0, 120.0, 210.0]


@pytest.mark.parametrize("fmt", ["webp", "apng"])
def test_an_animation_has_one_lossless_frame_per_view(renderer: Renderer, suzanne: PreparedMesh, fmt: str) -> None:
    out = {**SMALL, "layout": "animation", "format": fmt, "fps": 10, "loop": 3}
    result = views(renderer, suzanne, {"turntable": {"frames": 6}, "output": out})
    data, media = result.encode()
    assert media == f"image/{fmt}"
    animation = Image.open(io.BytesIO(data))
    assert animation.n_frames == 6 and animation.info["loop"] == 3
    for i in range(6):
        animation.seek(i)
        np.testing.assert_array_equal(np.asarray(animation.convert("RGBA")), result.frames[i])
        assert animation.info["duration"] == 100  # read by the frame's load
    faster = views(renderer, suzanne, {"turntable": {"frames": 6}, "output": {**out, "fps": 25}}).encode()[0]
    assert faster != data


def test_same_multi_view_request_gives_the_same_bytes(renderer: Renderer, suzanne: PreparedMesh) -> None:
    for out in ({"layout": "animation", "format": "webp"}, {"layout": "sheet", "format": "svg"}):
        params = {"turntable": {"frames": 3}, "output": {**SMALL, **out}}
        assert views(renderer, suzanne, params).encode()[0] == views(renderer, suzanne, params).encode()[0]


def test_an_svg_sheet_has_one_group_per_view_with_its_layers(renderer: Renderer, suzanne: PreparedMesh) -> None:
    named = [{"name": "front", "azimuth": 0.0}, {"name": "back", "azimuth": 180.0}]
    result = views(renderer, suzanne, {"views": named, "preset": "hidden_line",
                                       "output": {**SMALL, "layout": "sheet", "format": "svg", "labels": True}})
    data, media = result.encode()
    root = ElementTree.fromstring(data)
    assert media == "image/svg+xml" and (root.get("width"), root.get("height")) == ("128", "68")
    groups = [g for g in root.findall(f"{SVG}g")]
    assert [g.get("id") for g in groups] == ["view-front", "view-back"]
    assert groups[1].get("transform") == "translate(64 0)"
    single_svg = renderer.render(suzanne, RenderRequest.model_validate(
        {"camera": {"azimuth": 180.0}, "preset": "hidden_line", "output": {**SMALL, "format": "svg"}})).svg()
    one = ElementTree.fromstring(single_svg)
    inner = [g.get("{http://www.inkscape.org/namespaces/inkscape}label") for g in groups[1].findall(f"{SVG}g")]
    assert inner == [g.get("{http://www.inkscape.org/namespaces/inkscape}label") for g in one.findall(f"{SVG}g")]
    paths = [p.get("d") for p in groups[1].iter(f"{SVG}path")]
    assert paths == [p.get("d") for p in one.iter(f"{SVG}path")], "the view's lines are the single render's"
    assert [t.text for t in root.iter(f"{SVG}text")] == ["front", "back"]
    ids = [e.get("id") for e in root.iter() if e.get("id")]
    assert len(ids) == len(set(ids)), "ids are unique across views"


def ink_box(image: np.ndarray) -> tuple[int, int, int, int]:
    """(x0, x1, y0, y1) inclusive bounds of the non-white pixels."""
    ys, xs = np.nonzero((image[..., :3] < 250).any(axis=-1))
    return int(xs.min()), int(xs.max()), int(ys.min()), int(ys.max())


def test_a_three_view_sheet_lines_up_its_views_at_one_scale(renderer: Renderer) -> None:
    box = trimesh.creation.box(extents=(2.0, 1.0, 0.6))
    box.apply_translation((0.3, 0.1, -0.2))
    prepared = renderer.load(export_bytes(box, "obj"), "box.obj")
    result = views(renderer, prepared, {"preset": "three_view", "output": {"width": 160, "height": 160}})
    tiles = {t.name: t for t in result.layout.tiles}
    assert (tiles["top"].x, tiles["top"].y, tiles["front"].x, tiles["front"].y, tiles["right"].x) == (0, 0, 0, 160, 160)
    frames = dict(zip([s.name for s in result.specs], result.frames, strict=True))
    front, top, right = (ink_box(frames[n]) for n in ("front", "top", "right"))
    assert front[:2] == top[:2], "the front view's width is the top view's, pixel for pixel"
    assert front[2:] == right[2:], "the front view's height is the right view's"
    # one scale: the 2 × 1 × 0.6 box measures 2 : 1 in front, 0.6 deep in top and right
    # (ink extents: plus the 1.5 px silhouette and its antialiased edge)
    scale = {v["pixels_per_unit"] for v in result.provenance["views"]}
    assert len(scale) == 1
    (s,) = scale
    assert front[1] - front[0] == pytest.approx(2.0 * s, abs=4) and front[3] - front[2] == pytest.approx(1.0 * s, abs=4)
    assert top[3] - top[2] == pytest.approx(0.6 * s, abs=4) and right[1] - right[0] == pytest.approx(0.6 * s, abs=4)


def test_first_angle_and_iso_move_the_views(renderer: Renderer) -> None:
    prepared = renderer.load(cube_obj(), "cube.obj")
    result = views(renderer, prepared, {"preset": "three_view", "output": {
        "width": 64, "height": 64, "projection_method": "first_angle", "iso": True, "format": "svg"}})
    assert {t.name: (t.x, t.y) for t in result.layout.tiles} == {
        "front": (64, 0), "top": (64, 64), "right": (0, 0), "iso": (0, 64)}
    root = ElementTree.fromstring(result.encode()[0])
    assert [g.get("id") for g in root.findall(f"{SVG}g")] == ["view-front", "view-top", "view-right", "view-iso"]
    hidden = root.find(f".//{SVG}g[@id='view-front-hidden']")
    assert hidden is not None and hidden.get("stroke-dasharray"), "hidden lines are dashed"


def test_the_top_view_has_x_right_and_minus_z_up(renderer: Renderer) -> None:
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    box.apply_translation((3.0, 0.0, -3.0))  # off centre toward +x and -z
    both = trimesh.util.concatenate([box, trimesh.creation.box(extents=(1.0, 1.0, 1.0))])
    prepared = renderer.load(export_bytes(both, "obj"), "boxes.obj")
    top = single(renderer, prepared, {"elevation": 90.0, "projection": "orthographic"}, preset="flat")
    ys, xs = np.nonzero((top[..., :3] < 250).any(axis=-1))
    right_half = xs > 32
    assert right_half.any() and ys[right_half].mean() < 24, "the +x, -z box is up and right"


def test_render_refuses_a_multi_view_request(renderer: Renderer, suzanne: PreparedMesh) -> None:
    request = RenderRequest.model_validate({"turntable": {"frames": 2}, "output": {"layout": "sprite"}})
    with pytest.raises(RenderError, match="render_views"):
        renderer.render(suzanne, request)
    assert isinstance(renderer.run(suzanne, request), ViewsResult)


def test_progress_is_reported_after_each_view(renderer: Renderer, suzanne: PreparedMesh) -> None:
    seen: list[tuple[int, int]] = []
    request = RenderRequest.model_validate({"turntable": {"frames": 3}, "output": {**SMALL, "layout": "sprite"}})
    renderer.render_views(suzanne, request, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(1, 3), (2, 3), (3, 3)]


def test_a_title_block_names_the_drawing_its_scale_and_date(renderer: Renderer) -> None:
    prepared = renderer.load(cube_obj(), "cube.obj")
    block = {"title": "cube.obj", "date": "2026-12-15"}
    plain = views(renderer, prepared, {"preset": "three_view", "output": {"width": 64, "height": 64}})
    titled = views(renderer, prepared, {"preset": "three_view", "output": {"width": 64, "height": 64,
                                                                         "title_block": block}})
    sheet = decode(titled.encode()[0])
    assert sheet.shape[:2] == (128 + 28, 128)
    np.testing.assert_array_equal(sheet[:128], decode(plain.encode()[0]))
    assert (sheet[128:, :, :3] < 128).any(), "the block's frame and text are drawn"
    text = titled.title_block()
    scale = titled.provenance["views"][0]["pixels_per_unit"]
    assert text is not None and text.startswith("cube.obj") and f"{scale:.4g} px" in text and text.endswith("2026-12-15")
    svg = views(renderer, prepared, {"preset": "three_view", "output": {"width": 64, "height": 64, "format": "svg",
                                                                      "title_block": block}}).encode()[0]
    root = ElementTree.fromstring(svg)
    group = root.find(f"{SVG}g[@id='title-block']")
    assert group is not None and root.get("height") == "156"
    assert [t.text for t in group.iter(f"{SVG}text")] == [text]

"""The silhouette methods that are passes of their own (texture, back faces, image space),
against independent oracles: the outline of a fill-only mask, band widths, parameter effects,
and a clean GL state afterwards."""

from __future__ import annotations

from itertools import pairwise
from typing import Any

import numpy as np
import pytest
from meshgen import uv_sphere_obj
from oracles import dark, dilate, outline

SIZE = 256
BASE: dict[str, Any] = {"output": {"width": SIZE, "height": SIZE, "antialias": 1}}
FLAT_WHITE = {"mode": "flat", "color": "#ffffff"}
NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False},
            "boundary": {"enabled": False}}
METHODS = ["texture", "backface_lines", "backface_fill", "image_space"]
BUNNY = "stanford-bunny.obj"


def _request(method: str, *, fill: dict[str, Any] = FLAT_WHITE, output: dict[str, Any] | None = None,
             camera: dict[str, Any] | None = None, **silhouette: Any) -> dict[str, Any]:
    request: dict[str, Any] = {
        "output": {**BASE["output"], **(output or {})},
        "fill": fill,
        "lines": {**NO_LINES, "silhouette": {"method": method, "width": 2.0, **silhouette}},
    }
    if camera is not None:
        request["camera"] = camera
    return request


def _mask(s, camera: dict[str, Any] | None = None, **output: Any) -> np.ndarray:  # type: ignore[no-untyped-def]
    request: dict[str, Any] = {"output": {**BASE["output"], **output, "background": "transparent"},
                               "fill": FLAT_WHITE, "lines": NO_LINES}
    if camera is not None:
        request["camera"] = camera
    image, _ = s.render(request)
    return image[..., 3] > 0


def _coverage(mask: np.ndarray, image: np.ndarray) -> float:
    return float(dilate(dark(image), 1)[outline(mask)].mean())


@pytest.mark.parametrize("method", METHODS)
def test_every_method_draws_the_outline_of_the_bunny_mask(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    image, _ = s.render(_request(method))
    covered = _coverage(_mask(s), image)
    assert covered > 0.95, f"{method}: only {covered:.1%} of the outline has a silhouette line"


@pytest.mark.parametrize("method", METHODS)
def test_every_method_draws_the_outline_with_fill_none(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    image, _ = s.render(_request(method, fill={"mode": "none"}))
    assert _coverage(_mask(s), image) > 0.95
    # Nothing but lines: without a fill, every ink pixel is near the mask's outline or inside.
    assert not (dark(image) & ~dilate(_mask(s), 4)).any()


@pytest.mark.parametrize("method", METHODS)
def test_every_method_draws_the_outline_with_antialias_4(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    # 512 px: at 256 px with MSAA the texture ring, which lies wholly inside the outline,
    # leaves the ear tips' partly covered rim pixels grey (its known thinning, see the module).
    s = scene(BUNNY)
    image, _ = s.render(_request(method, output={"antialias": 4, "width": 512, "height": 512}))
    assert _coverage(_mask(s, antialias=4, width=512, height=512), image) > 0.95
    # Antialiased: the line has partial-coverage grey pixels, not only black and white.
    grey = (image[..., 0] > 40) & (image[..., 0] < 215)
    assert grey.sum() > 200


@pytest.mark.parametrize("method", METHODS)
def test_ink_over_a_transparent_background_is_the_line_color(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    image, _ = s.render(_request(method, fill={"mode": "none"}, color="#ff0000",
                                 output={"background": "transparent"}))
    alpha = image[..., 3]
    assert (alpha == 255).sum() > 100, "no opaque line pixels"
    # Straight alpha after unpremultiplying: every inked pixel is the line color, whatever
    # its coverage; the rest stays fully transparent.
    inked = image[alpha > 0]
    assert (inked[:, 0] >= 250).all() and (inked[:, 1:3] <= 5).all()
    assert alpha[~dilate(_mask(s), 6)].max() == 0


@pytest.mark.parametrize("method", METHODS)
def test_a_method_leaves_the_gl_state_as_it_found_it(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    s = scene("spot.obj")
    plain = {**BASE, "fill": {"mode": "lambert"},
             "lines": {**NO_LINES, "crease": {"enabled": True, "angle": 30.0}}}
    before, _ = s.render(plain)
    s.render(_request(method))
    s.render(_request(method, output={"antialias": 4, "background": "transparent"}))
    after, _ = s.render(plain)
    assert np.array_equal(before, after)


@pytest.mark.parametrize("method", METHODS)
def test_a_frame_does_not_depend_on_the_frames_before_it(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    # Cached buffers and per-framebuffer state (scissor, masks) must not carry over.
    spot, fandisk = scene("spot.obj"), scene("fandisk.obj")
    request = _request(method, camera={"azimuth": 40.0, "elevation": 25.0})
    first, _ = spot.render(request)
    fandisk.render(_request(method, output={"width": 300, "height": 200}))
    fandisk.render(_request(method))
    again, _ = spot.render(request)
    assert np.array_equal(first, again)


def test_backface_fill_thickness_grows_with_its_offset(scene) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    mask = _mask(s)
    rim = outline(mask).sum()
    bands = []
    for offset in (1.0, 2.0, 4.0, 8.0):
        image, _ = s.render(_request("backface_fill", offset=offset))
        # Ink beyond the mask per outline pixel: the band's width in pixels.
        bands.append(float((dark(image, 128) & ~mask).sum() / rim))
    assert all(a < b for a, b in pairwise(bands)), bands
    # The offset is the thickness: within 35% of it (outline corners, concave notches).
    assert all(abs(band - offset) < 0.35 * offset for band, offset in zip(bands, (1, 2, 4, 8), strict=True)), bands


def test_backface_fill_offset_defaults_to_the_width(scene) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    by_width, _ = s.render(_request("backface_fill", width=5.0))
    by_offset, _ = s.render(_request("backface_fill", width=1.0, offset=5.0))
    assert np.array_equal(by_width, by_offset)


def _ring_width(s, margin: float) -> float:  # type: ignore[no-untyped-def]
    """Mean ink along rays from the centre of a sphere seen orthographically: pixels of line."""
    camera = {"projection": "orthographic", "margin": margin}
    image, _ = s.render(_request("texture", camera=camera, width=3.0))
    ink = 1.0 - image[..., :3].mean(axis=-1) / 255.0
    ink[~_mask(s, camera=camera)] = 0.0  # the texture inks the surface only
    rows, cols = ink.shape
    return float(ink.sum(axis=1)[rows // 2 - 20:rows // 2 + 20].mean() / 2  # two rims per row
                 + ink.sum(axis=0)[cols // 2 - 20:cols // 2 + 20].mean() / 2) / 2


def test_texture_ring_keeps_its_width_at_any_size_thanks_to_mipmaps(scene) -> None:  # type: ignore[no-untyped-def]
    s = scene(uv_sphere_obj(48, 96))
    near, far = _ring_width(s, 1.1), _ring_width(s, 3.0)  # sphere radius ~116 px and ~43 px
    assert 2.0 < near < 4.0 and 2.0 < far < 4.0, (near, far)
    assert abs(near - far) < 0.6, (near, far)


@pytest.mark.parametrize("method", METHODS)
def test_width_changes_the_output(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    thin, _ = s.render(_request(method, width=1.0))
    thick, _ = s.render(_request(method, width=5.0))
    assert dark(thick).sum() > 1.3 * dark(thin).sum()


@pytest.mark.parametrize("method", METHODS)
def test_color_changes_the_output(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    image, _ = s.render(_request(method, color="#0000ff", width=3.0))
    r, g, b = (image[..., i].astype(int) for i in range(3))
    assert ((b > 200) & (r < 60) & (g < 60)).sum() > 200


@pytest.mark.parametrize("method", METHODS)
def test_enabled_false_draws_no_silhouette(scene, method: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(BUNNY)
    off, _ = s.render(_request(method, enabled=False))
    bare, _ = s.render({**BASE, "fill": FLAT_WHITE, "lines": NO_LINES})
    assert np.array_equal(off, bare)


def test_image_space_thresholds_change_the_output(scene) -> None:  # type: ignore[no-untyped-def]
    s = scene("fandisk.obj")
    camera = {"azimuth": 30.0, "elevation": 30.0}
    count = {}
    for name, params in {"default": {}, "loose_normals": {"normal_threshold": 20.0},
                         "strict_normals": {"normal_threshold": 120.0},
                         "loose_depth": {"depth_threshold": 0.002, "normal_threshold": 180.0},
                         "strict_depth": {"depth_threshold": 0.5, "normal_threshold": 180.0}}.items():
        image, _ = s.render(_request("image_space", camera=camera, **params))
        count[name] = int(dark(image).sum())
    # Lower thresholds find more edges (creases by normal, contours by depth).
    assert count["loose_normals"] > count["default"] > count["strict_normals"], count
    assert count["loose_depth"] > count["strict_depth"], count


def test_image_space_finds_the_creases_of_a_cube_and_nothing_inside_its_faces(scene) -> None:  # type: ignore[no-untyped-def]
    from meshgen import cube_obj

    s = scene(cube_obj(2.0))
    camera = {"azimuth": 35.0, "elevation": 25.0, "projection": "orthographic"}
    image, _ = s.render(_request("image_space", camera=camera, width=2.0))
    mask = _mask(s, camera=camera)
    ink = dark(image)
    assert _coverage(mask, image) > 0.95
    # Three visible faces meet in three creases: ink inside the mask beyond its outline band.
    inner = ink & mask & ~dilate(outline(mask), 3)
    assert inner.sum() > 3 * 40
    # Face interiors are plain: the flat white fill remains in most of the mask.
    assert (mask & ~ink).sum() > 0.85 * mask.sum()

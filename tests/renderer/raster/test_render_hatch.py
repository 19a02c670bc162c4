"""Hatch fill (PNG): ink per band on a sphere against width / spacing, both spaces; every
parameter changes the picture; the hatch follows the model in object space."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from meshgen import uv_sphere_obj

from api_schemas.request import RenderRequest

NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}
LIGHT = [0.5, 0.5, 0.7071]  # view space
# darkest first; bands 0 and 1 crossed: ink 2w/s (well, 1 - (1 - w/s)^2), then w/s, light to dark rising
SPACING = [8.0, 10.0, 6.0, 12.0]
SIZE = 512


def _hatch(scene, size: int = SIZE, camera: dict[str, Any] | None = None, **fill: Any) -> np.ndarray:  # type: ignore[no-untyped-def]
    s = scene(uv_sphere_obj(96, 192), "obj")
    params = {
        "output": {"width": size, "height": size, "background": "#ffffff"},
        "camera": {"projection": "orthographic", **(camera or {})},
        "light": {"direction": LIGHT, "space": "view"},
        "fill": {"mode": "hatch", "spacing": SPACING, "cross_from": 2, **fill},
        "lines": NO_LINES,
    }
    image, _ = s.render(params)
    return image


def sphere_bands(image: np.ndarray, bands: int, margin: float = 0.03, fit: float = 1.1) -> np.ndarray:
    """(h, w) int: the band of each pixel from the analytic sphere (-1 off it and within
    ``margin`` of a band edge or the outline). Centre and radius from the covered pixels of an
    untouched render would do; the orthographic fit puts the sphere at the centre with radius
    half the side / camera margin (``fit``)."""
    h, w = image.shape[:2]
    r = (h / 2) / fit
    y, x = np.mgrid[0:h, 0:w] + 0.5
    nx, ny = (x - w / 2) / r, (h / 2 - y) / r
    rho2 = nx * nx + ny * ny
    nz = np.sqrt(np.clip(1 - rho2, 0, 1))
    light = np.asarray(LIGHT) / np.linalg.norm(LIGHT)
    s = np.clip(nx * light[0] + ny * light[1] + nz * light[2], 0, 1) * bands
    band = np.minimum(np.floor(s), bands - 1).astype(int)
    edge = np.abs(s - np.round(s)) < margin * bands
    band[(rho2 > 0.92) | (edge & (s > 0.5) & (s < bands - 0.5))] = -1
    return band


def ink_per_band(image: np.ndarray, bands: int, fit: float = 1.1) -> np.ndarray:
    ink = 1.0 - image[..., :3].mean(axis=-1) / 255.0
    band = sphere_bands(image, bands, fit=fit)
    return np.array([ink[band == k].mean() for k in range(bands)])


def expected_ink(width: float, spacing: list[float], cross_from: int) -> np.ndarray:
    single = np.array([width / s if s else 0.0 for s in spacing])
    crossed = np.arange(len(spacing)) < cross_from
    return np.where(crossed, 1 - (1 - single) ** 2, single)


@pytest.mark.parametrize("space", ["screen", "object"])
def test_ink_per_band_rises_to_the_dark_and_matches_width_over_spacing(scene, space: str) -> None:  # type: ignore[no-untyped-def]
    measured = ink_per_band(_hatch(scene, space=space), 4)
    expected = expected_ink(1.0, SPACING, 2)
    assert np.all(np.diff(measured) < 0), measured  # band 0 (darkest) has the most ink
    np.testing.assert_allclose(measured, expected, rtol=0.10)
    # "doubled where crossed": within 10 % of 2 w / s at these spacings
    np.testing.assert_allclose(measured[:2], 2.0 / np.array(SPACING[:2]), rtol=0.10)



@pytest.mark.parametrize("camera", [{"azimuth": 70.0, "elevation": -30.0}, {"margin": 3.0}])
def test_object_space_density_holds_as_the_model_turns_and_shrinks(scene, camera: dict[str, Any]) -> None:  # type: ignore[no-untyped-def]
    """Tonal-art-map levels: seen from elsewhere, or 3x smaller (more planes per pixel),
    the ink per band stays at width / spacing."""
    image = _hatch(scene, space="object", camera={"projection": "orthographic", **camera})
    measured = ink_per_band(image, 4, fit=camera.get("margin", 1.1))
    np.testing.assert_allclose(measured, expected_ink(1.0, SPACING, 2), rtol=0.10)


@pytest.mark.parametrize("change", [
    {"bands": 3, "spacing": None}, {"color": "#ff0000"}, {"width": 2.0}, {"spacing": [6.0, 10.0, 6.0, 0.0]},
    {"angles": [0.0, 0.0, 90.0, 45.0]}, {"cross_from": 0}, {"space": "object"},
])
def test_every_hatch_parameter_changes_the_picture(scene, change: dict[str, Any]) -> None:  # type: ignore[no-untyped-def]
    base = _hatch(scene, size=128)
    assert not np.array_equal(base, _hatch(scene, size=128, **change))


def test_default_spacing_leaves_the_lightest_band_blank(scene) -> None:  # type: ignore[no-untyped-def]
    measured = ink_per_band(_hatch(scene, spacing=None, cross_from=0), 4)
    np.testing.assert_allclose(measured, [1 / 4, 1 / 6, 1 / 9, 0.0], rtol=0.10, atol=0.003)


def test_red_ink_on_a_transparent_background(scene) -> None:  # type: ignore[no-untyped-def]
    s = scene(uv_sphere_obj(48, 96), "obj")
    image, _ = s.render({"output": {"width": 128, "height": 128, "background": "transparent"},
                         "fill": {"mode": "hatch", "color": "#ff0000"}, "lines": NO_LINES})
    inked = image[..., 3] > 200
    assert inked.sum() > 200 and np.all(image[inked][:, :3] == [255, 0, 0])
    assert (image[..., 3] == 0).mean() > 0.5  # paper stays transparent between the lines


def test_object_space_hatching_turns_with_the_model(scene) -> None:  # type: ignore[no-untyped-def]
    """A sphere under a view-space light looks the same from every azimuth: screen-space
    hatching does too, object-space hatching (fixed to the model) does not."""
    def change(space: str) -> float:
        a = _hatch(scene, size=256, space=space, camera={"azimuth": 0.0}).astype(float)
        b = _hatch(scene, size=256, space=space, camera={"azimuth": 25.0}).astype(float)
        return float(np.abs(a - b).mean())
    assert change("screen") < 1.0 and change("object") > 5.0


@pytest.mark.parametrize("lines", [
    {"wireframe": {"enabled": True, "method": "texture"}},
    {"wireframe": {"enabled": True, "method": "stencil"}},
    {"hidden": {"mode": "show"}},
    {"halo": {"width": 2.0}},
    {"silhouette": {"method": "image_space"}},
])
@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_hatching_goes_with_every_line_technique(scene, lines: dict[str, Any], fmt: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(uv_sphere_obj(16, 32), "obj")
    out = {"width": 96, "height": 96, "format": fmt, **({"svg_fill": "vector"} if fmt == "svg" else {})}
    result = s.renderer.render(s.prepared, RenderRequest.model_validate(
        {"output": out, "fill": {"mode": "hatch", "spacing": [3.0, 4.0, 5.0, 0.0]}, "lines": lines}))
    if fmt == "png":
        inked = result.image[..., :3].max(axis=-1) < 128
        assert 0.02 < inked.mean() < 0.6
    else:
        assert b'id="hatch"' in result.svg()

"""``fill.smoothing``: toon bands of a noisy (scan-like) sphere follow the sphere, not the noise."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from meshgen import export_bytes
from scipy import ndimage  # type: ignore[import-untyped]

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.prepared import PreparedMesh

SIZE = 200


def sphere(noise: float) -> bytes:
    """An icosphere (5120 faces) whose vertices move radially at random by up to ``noise`` ×
    the mean edge length (scan-like noise: bench/ uses 0.15)."""
    mesh = trimesh.creation.icosphere(subdivisions=4)
    rng = np.random.default_rng(7)
    step = noise * mesh.edges_unique_length.mean()
    mesh.vertices *= (1 + step * rng.uniform(-1, 1, len(mesh.vertices)))[:, None]
    return export_bytes(mesh, "ply")


def toon(renderer: Renderer, data: bytes, smoothing: int) -> np.ndarray:
    prepared = renderer.load(data, "sphere.ply")
    request = RenderRequest.model_validate({
        "fill": {"mode": "toon", "tones": {"count": 3}, "ramp_filter": "nearest", "smoothing": smoothing,
                 "specular": {"enabled": False}},
        "lines": {"silhouette": {"enabled": False}, "crease": {"enabled": False}},
        "output": {"width": SIZE, "height": SIZE, "antialias": 1, "background": "transparent"},
    })
    image: np.ndarray = renderer.render(prepared, request).image
    return image


# the three tones (default color, dark 0.35)
PALETTE = np.outer(np.linspace(0.35, 1.0, 3), [0xF0, 0xA0, 0x40])


MIN_REGION = 20  # pixels: smaller specks are the staircase where a band meets the outline


def regions(image: np.ndarray) -> int:
    """Connected regions (8-neighbourhood) of the object's pixels of each tone, of at least
    ``MIN_REGION`` pixels."""
    inside = image[..., 3] > 0
    tone = np.argmin(((image[..., None, :3].astype(float) - PALETTE) ** 2).sum(axis=-1), axis=-1)
    total = 0
    for k in range(len(PALETTE)):
        labels, _ = ndimage.label(inside & (tone == k), structure=np.ones((3, 3)))
        total += int((np.bincount(labels.ravel())[1:] >= MIN_REGION).sum())
    return total


@pytest.fixture(scope="module")
def clean(session_renderer: Renderer) -> np.ndarray:
    return toon(session_renderer, sphere(0.0), 0)


def test_noise_breaks_the_bands_and_smoothing_mends_them(renderer: Renderer, clean: np.ndarray) -> None:
    noisy = sphere(0.4)
    assert regions(clean) == 3  # three bands
    rough = toon(renderer, noisy, 0)
    assert regions(rough) > 10
    smoothed = toon(renderer, noisy, 8)
    assert regions(smoothed) <= 4
    # What still differs from the clean sphere is the displaced geometry itself (outline and
    # band edges move by a pixel): measured 6.2 % of the pixels against 11.1 % unsmoothed;
    # the test below shows the sphere's own normals on this geometry differ by 6.6 %.
    differ = (smoothed != clean).any(axis=-1).mean()
    assert differ <= 0.6 * (rough != clean).any(axis=-1).mean() and differ <= 0.07, differ


@pytest.mark.parametrize("noise", [0.15, 0.4])
def test_smoothing_recovers_the_shading_of_the_surface_the_scan_was_taken_of(
        renderer: Renderer, clean: np.ndarray, noise: float, monkeypatch: pytest.MonkeyPatch) -> None:
    """The clean sphere's image is out of reach on displaced geometry (the outline itself
    moves), so the oracle is the noisy mesh shaded with the true sphere's normals: radial at
    every vertex. Smoothing must come within 2 % of its pixels; unsmoothed is far off."""
    noisy = sphere(noise)
    rough, smoothed = toon(renderer, noisy, 0), toon(renderer, noisy, 8)

    def radial(self: PreparedMesh, smoothing: int) -> np.ndarray:
        v = self.mesh.vertices.astype(np.float64) - self.center
        return (v / np.linalg.norm(v, axis=1, keepdims=True)).astype(np.float32)[self.mesh.faces]

    monkeypatch.setattr(PreparedMesh, "shading_normals", radial)
    own = Renderer()  # its own GPU caches: the fill's normals are uploaded per renderer
    try:
        ideal = toon(own, noisy, 8)
    finally:
        own.close()
    assert regions(ideal) <= 4  # the bound: one region per band plus the highlight
    geometry = (ideal != clean).any(axis=-1).mean()  # what the displacement alone changes
    assert geometry > 0.02  # measured 2.7 % (noise 0.15) and 6.5 % (0.4): the oracle is needed
    assert (rough != ideal).any(axis=-1).mean() > 0.02  # measured 2.8 % and 9.0 %
    differ = (smoothed != ideal).any(axis=-1).mean()
    assert differ <= 0.02, differ  # measured 0.56 % and 0.77 %


def test_smoothing_leaves_the_outline_and_the_clean_sphere(renderer: Renderer, clean: np.ndarray) -> None:
    noisy = sphere(0.4)
    background = toon(renderer, noisy, 0)[..., 3] == 0
    assert np.array_equal(background, toon(renderer, noisy, 8)[..., 3] == 0)  # geometry unchanged
    assert (toon(renderer, sphere(0.0), 4) != clean).any(axis=-1).mean() < 0.01

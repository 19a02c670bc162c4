"""Toon fill: exact tones with nearest filtering, smoothed edges with linear, highlights."""

from __future__ import annotations

import numpy as np
from meshgen import uv_sphere_obj

NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}
TONES = ["#203040", "#6080a0", "#c0e0ff"]


def _toon(scene, **fill):  # type: ignore[no-untyped-def]
    s = scene(uv_sphere_obj(48, 96), "obj")
    params = {
        "output": {"width": 256, "height": 256, "antialias": 1, "background": "transparent"},
        "fill": {"mode": "toon", "tones": TONES, "specular": {"enabled": False}, **fill},
        "lines": NO_LINES,
    }
    image, _ = s.render(params)
    return image


def _object_colors(image: np.ndarray) -> set[tuple[int, ...]]:
    inside = image[..., 3] == 255
    return {tuple(int(c) for c in px) for px in image[inside][:, :3]}


def test_nearest_ramp_gives_exactly_the_given_tones(scene) -> None:  # type: ignore[no-untyped-def]
    colors = _object_colors(_toon(scene, ramp_filter="nearest"))
    expected = {tuple(int(h[i : i + 2], 16) for i in (1, 3, 5)) for h in TONES}
    assert colors == expected


def test_linear_ramp_adds_in_between_colors_at_band_edges(scene) -> None:  # type: ignore[no-untyped-def]
    nearest = _toon(scene, ramp_filter="nearest")
    linear = _toon(scene, ramp_filter="linear")
    assert len(_object_colors(linear)) > 3
    # Smoothing happens only near band edges: most of the object keeps its exact tone.
    same = np.all(nearest == linear, axis=-1)[nearest[..., 3] == 255]
    assert same.mean() > 0.8


def test_specular_adds_one_highlight_tone(scene) -> None:  # type: ignore[no-untyped-def]
    image = _toon(scene, ramp_filter="nearest", specular={"enabled": True, "threshold": 0.95, "color": "#ff00ff"})
    inside = image[..., 3] == 255
    magenta = np.all(image[..., :3] == [255, 0, 255], axis=-1) & inside
    assert 0 < magenta.sum() < 0.2 * inside.sum()


def test_tone_count_over_a_base_color(scene) -> None:  # type: ignore[no-untyped-def]
    image = _toon(scene, tones={"count": 4, "color": "#ff8000", "dark": 0.25})
    colors = _object_colors(image)
    assert len(colors) == 4
    assert (255, 128, 0) in colors and (64, 32, 0) in colors

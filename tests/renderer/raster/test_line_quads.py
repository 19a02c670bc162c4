"""Line quads (lines.geom + line_stroke.glsl) against the analytic coverage of a stroke:
``clamp(w / 2 + 1/2 - d, 0, 1)`` at a pixel centre ``d`` px from the segment. The quad
reaches only 1/2 px past the half width on single-sampled targets (1 px under MSAA): no
pixel that the ramp inks may fall outside it."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from api_schemas.request import RenderRequest
from renderer.camera import make_view

SIZE = 128
TURN = math.radians(17.0)  # the square turned in its plane: edges cross pixels at every offset


def _square_obj() -> bytes:
    c, s = math.cos(TURN), math.sin(TURN)
    corners = [(c * x - s * y, s * x + c * y) for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    text = "".join(f"v {x:.9f} {y:.9f} 0\n" for x, y in corners) + "f 1 2 3\nf 1 3 4\n"
    return text.encode()


def _request(width: float, antialias: int) -> dict[str, Any]:
    return {"output": {"width": SIZE, "height": SIZE, "antialias": antialias},
            "camera": {"projection": "orthographic", "azimuth": 0, "elevation": 0},
            "fill": {"mode": "flat", "color": "#ffffff"},
            "lines": {"silhouette": {"enabled": False}, "crease": {"enabled": False},
                      "boundary": {"enabled": True, "width": width, "color": "#000000"}}}


def _analytic(prepared, params: dict[str, Any], width: float) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """(coverage, where): the stroke's analytic coverage at each pixel centre of the image
    (row 0 at the top), and the pixels to judge: within reach of an edge's middle 80 %
    (away from the corners, where two strokes overlap)."""
    request = RenderRequest.model_validate(params)
    view = make_view(request.camera, prepared.center, prepared.radius, SIZE, SIZE)
    v = np.c_[prepared.mesh.vertices, np.ones(len(prepared.mesh.vertices))] @ view.mvp.T
    screen = (v[:, :2] / v[:, 3:] * 0.5 + 0.5) * SIZE
    y, x = np.mgrid[0:SIZE, 0:SIZE]
    centres = np.stack([x + 0.5, SIZE - (y + 0.5)], axis=-1)  # GL window coordinates
    coverage = np.zeros((SIZE, SIZE))
    where = np.zeros((SIZE, SIZE), dtype=bool)
    for a, b in zip(screen, np.roll(screen, -1, axis=0), strict=True):
        ab = b - a
        t = ((centres - a) @ ab) / (ab @ ab)
        d = np.linalg.norm(centres - (a + np.clip(t, 0, 1)[..., None] * ab), axis=-1)
        coverage = np.maximum(coverage, np.clip(width / 2 + 0.5 - d, 0, 1))
        where |= (t > 0.1) & (t < 0.9) & (d < width / 2 + 2)
    return coverage, where


def _ink_and_coverage(renderer, width: float, antialias: int):  # type: ignore[no-untyped-def]
    """The square's line drawn at ``width`` and ``antialias``: its ink per pixel (0..1), the
    analytic coverage and the pixels judged (see :func:`_analytic`)."""
    prepared = renderer.load(_square_obj(), "square.obj")
    params = _request(width, antialias)
    image = renderer.render(prepared, RenderRequest.model_validate(params)).image
    ink = 1.0 - image[..., :3].astype(float).mean(axis=2) / 255.0
    return (ink, *_analytic(prepared, params, width))


@pytest.mark.parametrize("width", [1.0, 1.5, 2.5, 4.0])
def test_single_sampled_line_pixels_are_the_analytic_coverage(renderer, width: float) -> None:  # type: ignore[no-untyped-def]
    ink, coverage, where = _ink_and_coverage(renderer, width, 1)
    assert where.sum() > 100
    # the ramp's last fringe pixels (coverage just above 0) are drawn too
    fringe = where & (coverage > 0) & (coverage < 0.25)
    assert fringe.sum() > 20
    assert np.abs(ink - coverage)[where].max() <= 0.02


@pytest.mark.parametrize("width", [1.0, 2.5])
def test_multisampled_line_pixels_keep_their_fringe(renderer, width: float) -> None:  # type: ignore[no-untyped-def]
    # Under MSAA the fragment's coverage lands on the samples inside the quad: a quad cut at
    # the ramp's end would lose the fringe pixels' outer samples (ink well under the ramp).
    ink, coverage, where = _ink_and_coverage(renderer, width, 4)
    fringe = where & (coverage > 0.1) & (coverage < 0.5)
    assert fringe.sum() > 20
    assert np.median((coverage - ink)[fringe]) <= 0.02

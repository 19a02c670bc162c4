"""Image-space silhouettes against a numpy oracle, and the passes' shortcuts against what
they skip: the crack flags packed 4 x 4 pixels to a word, the ink drawn only over the words
with a crack within reach, the passes scissored to the box of the projected vertices, and
the back-face lines drawn by the program that never discards."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

import renderer.raster.passes.silhouette_backface as backface
from renderer.raster.passes.image_space import ImageBuffers, _mesh_box

SIZE = 256
NO_LINES = {"crease": {"enabled": False}, "boundary": {"enabled": False}}


def _request(method: str, width: float, antialias: int = 1, background: str = "#ffffff") -> dict[str, Any]:
    return {"output": {"width": SIZE, "height": SIZE, "antialias": antialias, "background": background},
            "fill": {"mode": "flat", "color": "#ffffff"},
            "lines": {**NO_LINES, "silhouette": {"method": method, "width": width, "color": "#000000"}}}


def _oracle_cracks(g: np.ndarray, depth_threshold: float, normal_threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """(h, w) bool cracks to the right and above each pixel of the (h, w, 4) G-buffer (row 0
    the bottom), by the definition in image_space.py: object against background, a normal
    turn over the threshold, or a depth jump that neither side's linear extrapolation
    explains."""
    cos = np.float32(np.cos(np.radians(normal_threshold)))
    pad = np.pad(g, ((1, 2), (1, 2), (0, 0)), mode="edge")  # at() clamps to the texture
    h, w = g.shape[:2]

    def at(dy: int, dx: int) -> np.ndarray:
        return pad[1 + dy:1 + dy + h, 1 + dx:1 + dx + w]

    def crack(step: tuple[int, int]) -> np.ndarray:
        a, b, a0, b1 = at(0, 0), at(*step), at(-step[0], -step[1]), at(2 * step[0], 2 * step[1])
        ia, ib = a[..., 3] >= 0, b[..., 3] >= 0
        turn = (a[..., :3] * b[..., :3]).sum(axis=2) < cos
        jump = np.abs(b[..., 3] - a[..., 3])
        miss_a = np.where(a0[..., 3] >= 0, np.abs(b[..., 3] - (2 * a[..., 3] - a0[..., 3])), jump)
        miss_b = np.where(b1[..., 3] >= 0, np.abs(a[..., 3] - (2 * b[..., 3] - b1[..., 3])), jump)
        missed = (jump > depth_threshold) & (np.minimum(miss_a, miss_b) > depth_threshold)
        return (ia != ib) | (ia & ib & (turn | missed))

    return crack((0, 1)), crack((1, 0))


def _oracle_coverage(right: np.ndarray, up: np.ndarray, width: float) -> np.ndarray:
    """(h, w) float ink coverage: a one-pixel ramp on the distance from each pixel centre to
    the nearest flagged crack segment (unit segments between pixels)."""
    half = width / 2
    reach = int(np.ceil(half + 0.5))
    h, w = right.shape
    best = np.full((h, w), np.inf)
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            # the flags of pixel p + (dx, dy), seen from p (False beyond the frame)
            shifted = [np.zeros((h, w), dtype=bool) for _ in range(2)]
            ys, yd = slice(max(dy, 0), h + min(dy, 0)), slice(max(-dy, 0), h + min(-dy, 0))
            xs, xd = slice(max(dx, 0), w + min(dx, 0)), slice(max(-dx, 0), w + min(-dx, 0))
            shifted[0][yd, xd] = right[ys, xs]
            shifted[1][yd, xd] = up[ys, xs]
            d_right = np.hypot(abs(dx + 0.5), max(abs(dy) - 0.5, 0.0))
            d_up = np.hypot(max(abs(dx) - 0.5, 0.0), abs(dy + 0.5))
            best = np.where(shifted[0], np.minimum(best, d_right), best)
            best = np.where(shifted[1], np.minimum(best, d_up), best)
    return np.clip(half + 0.5 - best, 0.0, 1.0)


def _gbuffer(renderer: Any) -> np.ndarray:
    """The (h, w, 4) float32 G-buffer of the last SIZE x SIZE frame, row 0 the bottom."""
    buffers: ImageBuffers | None = renderer.pass_cache.lru("image_space", 2, ImageBuffers.release).get((SIZE, SIZE))
    assert buffers is not None
    with renderer.current:
        data = buffers.gbuffer.read()
    return np.frombuffer(data, dtype=np.float16).reshape(SIZE, SIZE, 4).astype(np.float32)


def _clear_gbuffer(renderer: Any) -> None:
    """Background everywhere, so the texels no frame has written read as what they are."""
    buffers: ImageBuffers | None = renderer.pass_cache.lru("image_space", 2, ImageBuffers.release).get((SIZE, SIZE))
    if buffers is not None:
        background = np.zeros((SIZE, SIZE, 4), dtype=np.float16)
        background[..., 3] = -1
        with renderer.current:
            buffers.gbuffer.write(background.tobytes())


@pytest.mark.parametrize("mesh", ["fandisk.obj", "stanford-bunny.obj"])
@pytest.mark.parametrize("width", [1.0, 2.5, 9.0])  # reach 1, 2 and 5 (ink words 1 and 2 away)
def test_image_space_ink_is_the_distance_ramp_to_the_cracks_of_its_gbuffer(  # type: ignore[no-untyped-def]
        scene, renderer, mesh: str, width: float) -> None:
    s = scene(mesh)
    s.render(_request("image_space", width))  # makes the buffers of this size
    _clear_gbuffer(renderer)
    image, _ = s.render(_request("image_space", width))
    right, up = _oracle_cracks(_gbuffer(renderer), 0.02, 50.0)
    coverage = _oracle_coverage(right, up, width)[::-1]  # image rows run top down
    expected = 255.0 * (1.0 - coverage)  # opaque black over white
    got = image[..., 0].astype(float)
    assert (coverage > 0).sum() > 300  # lines were drawn
    off = np.abs(got - expected) > 1.5
    # float32 sums in another order may flip a crack that sits on a threshold: a few pixels
    assert off.mean() < 0.0005, f"{off.sum()} pixels off the oracle's ink"


def test_the_mesh_box_bounds_the_projected_vertices_and_gives_up_behind_the_eye() -> None:
    # w = z: the vertices (x, y, 1) land at NDC (x, y); NDC 0.5 on a 100 px frame is pixel
    # 75, -0.25 pixel 37.5 (floored), and a vertex at z = -1 lies behind the eye.
    mvp = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 0]], dtype=np.float64)
    t = SimpleNamespace(view=SimpleNamespace(mvp=mvp), size=(100, 100))

    def box(vertices: list[list[float]], margin: int) -> tuple[int, int, int, int] | None:
        prepared = SimpleNamespace(mesh=SimpleNamespace(vertices=np.array(vertices, dtype=np.float32)))
        return _mesh_box(t, prepared, margin)  # type: ignore[arg-type]

    assert box([[-0.5, -0.25, 1], [0.5, 0.5, 1], [0.0, 0.0, 1]], 0) == (25, 37, 50, 38)
    assert box([[-0.5, -0.25, 1], [0.5, 0.5, 1]], 3) == (22, 34, 56, 44)
    assert box([[-2, -2, 1], [2, 2, 1]], 1) == (0, 0, 100, 100)  # clamped to the frame
    assert box([[-0.5, -0.25, 1], [0.5, 0.5, -1]], 0) is None


@pytest.mark.parametrize("mesh", ["fandisk.obj", "stanford-bunny.obj"])
@pytest.mark.parametrize("antialias", [1, 4])
@pytest.mark.parametrize("background", ["#ffffff", "transparent"])
def test_back_face_lines_without_discard_draw_what_the_discarding_program_draws(  # type: ignore[no-untyped-def]
        scene, monkeypatch: pytest.MonkeyPatch, mesh: str, antialias: int, background: str) -> None:
    s = scene(mesh)
    request = _request("backface_lines", 2.5, antialias, background)
    blended, _ = s.render(request)
    draw_edges = backface.draw_edges

    def discarding(*args: Any, **kwargs: Any) -> None:
        assert kwargs.pop("program") == "lines_blend"
        draw_edges(*args, program="lines", **kwargs)

    monkeypatch.setattr(backface, "draw_edges", discarding)
    discarded, _ = s.render(request)
    assert (blended[..., :3] < 128).all(axis=2).sum() > 300  # lines were drawn
    assert np.array_equal(blended, discarded)

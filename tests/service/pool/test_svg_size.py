"""The SVG size bound: never below what write_svg writes, and not far above it."""

from __future__ import annotations

import numpy as np
import pytest

from renderer.vector.fill import Region
from renderer.vector.polylines import Polylines
from renderer.vector.svg import Drawing, Halo, LineLayer, Stroke, write_svg
from service.pool.svg_size import estimate_svg_bytes


def polylines(rng: np.random.Generator, count: int, scale: float) -> Polylines:
    sizes = rng.integers(2, 40, count)
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    points = rng.uniform(-scale, scale, (int(offsets[-1]), 3))
    return Polylines(points, offsets, rng.random(count) < 0.3)


@pytest.mark.parametrize("scale", [5.0, 900.0, 4096.0, 1e6])
def test_the_bound_is_never_below_the_written_size(scale: float) -> None:
    rng = np.random.default_rng(int(scale))
    lines, outline, rings = polylines(rng, 300, scale), polylines(rng, 50, scale), polylines(rng, 20, scale)
    halo = Halo(polylines(rng, 300, scale), np.arange(300), Stroke("#ffffff80", 6.5))
    drawing = Drawing(width=4096, height=4096, title="inkmesh render 4096x4096", metadata='{"a": "<&>"}',
                      background="#fafafa", raster_fill=bytes(range(256)) * 40,
                      layers=[LineLayer("crease", Stroke("#000000", 1.5, 2.0), lines, halo),
                              LineLayer("silhouette", Stroke("#102030cc", 2.0), outline)],
                      vector_fill=[Region((10, 20, 30, 128), rings)])
    written = len(write_svg(drawing))
    size = estimate_svg_bytes(drawing)
    assert written <= size.bytes < 2 * written + 4096
    assert size.paths == 300 + 300 + 50 + 20
    assert size.points == sum(len(p.points) for p in (lines, halo.lines, outline, rings))


def test_an_empty_drawing_is_its_header() -> None:
    drawing = Drawing(width=10, height=10, title="t", metadata="{}", background=None, layers=[])
    assert len(write_svg(drawing)) <= estimate_svg_bytes(drawing).bytes < 2_000

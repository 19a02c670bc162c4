"""Vector hatching: lines stay inside their band (point-in-polygon on every vertex), never
cross a visible silhouette, follow the band's spacing, are deterministic and few enough."""

from __future__ import annotations

from functools import reduce
from pathlib import Path
from typing import Any

import contourpy
import numpy as np
import pytest
import shapely
from meshgen import uv_sphere_obj
from svg_oracles import layer_lines, layers, parse

from api_schemas.fill import HatchFill
from api_schemas.request import RenderRequest
from renderer.camera import make_view
from renderer.mesh import load_mesh
from renderer.plan import hatch_plan
from renderer.prepared import PreparedMesh
from renderer.vector.hatch import Boundary, band_boundaries, clip_lines, cut_along, hatch_lines
from renderer.vector.polylines import Polylines

SPHERE = PreparedMesh.build(load_mesh(uv_sphere_obj(24, 48), "sphere.obj"))


def _svg(renderer, prepared: PreparedMesh, size: int = 512, **params: Any) -> bytes:  # type: ignore[no-untyped-def]
    request = RenderRequest.model_validate({
        "output": {"format": "svg", "width": size, "height": size, "svg_fill": "vector"},
        "fill": {"mode": "hatch"}, **params})
    svg: bytes = renderer.render(prepared, request).svg()
    return svg


def _rings_index(size: int = 200) -> np.ndarray:
    """A disk of 4 concentric bands (0 outside .. 3 in the middle), -1 around it."""
    y, x = np.mgrid[0:size, 0:size] + 0.5
    r = np.hypot(x - size / 2, y - size / 2) / (size / 2)
    index = np.where(r < 1, np.minimum((4 * (1 - r)).astype(np.int16), 3), -1).astype(np.int16)
    return index


def _traced(index: np.ndarray, k: int) -> Polylines:
    """Band ``k``'s outlines by contourpy (the oracle): marching squares at 0.5 on its mask,
    one pixel of padding, pixel centres at +0.5: closed rings, each repeating its first point."""
    z = np.pad(index == k, 1).astype(np.float64)
    points, offsets = contourpy.contour_generator(z=z, line_type="ChunkCombinedOffset", name="serial").lines(0.5)
    xy = np.asarray(points[0], np.float64) - 0.5 if points[0] is not None else np.zeros((0, 2))
    offs = np.asarray(offsets[0], np.int64) if offsets[0] is not None else np.zeros(1, np.int64)
    return Polylines(np.hstack([xy, np.zeros((len(xy), 1))]), offs, np.ones(len(offs) - 1, bool))


def _edges(b: Boundary) -> np.ndarray:
    e = np.hstack([b.start, b.end])
    return e[np.lexsort(e.T[::-1])]


def _even_odd(rings: Polylines) -> shapely.Geometry:
    """The region of ``rings`` by shapely alone: the symmetric difference of their polygons."""
    polys = [shapely.Polygon(rings.points[a:b, :2]) for a, b in
             zip(rings.offsets[:-1].tolist(), rings.offsets[1:].tolist(), strict=True)]
    return reduce(shapely.symmetric_difference, polys, shapely.Polygon())


def _plan(**fill: Any):  # type: ignore[no-untyped-def]
    view = make_view(RenderRequest().camera, SPHERE.center, SPHERE.radius, 200, 200)
    return hatch_plan(HatchFill(**fill), SPHERE, view, scale=1, paper=(1.0, 1.0, 1.0, 1.0))


@pytest.mark.parametrize("seed", range(6))
def test_band_outlines_are_the_marching_squares_of_contourpy(seed: int) -> None:
    """The same directed edges (band on the left) and the same rings, saddles included:
    random bands on small grids are mostly saddles; the disk is long smooth rings."""
    rng = np.random.default_rng(seed)
    index = _rings_index() if seed == 0 else rng.integers(-1, 3, rng.integers(2, 40, 2)).astype(np.int16)
    ours = band_boundaries(index, 4, 1)
    for k in range(4):
        rings = _traced(index, k)
        assert np.array_equal(_edges(ours[k]), _edges(Boundary.of_rings(rings)))
        assert ours[k].rings == len(rings)
        assert np.array_equal(np.sort(ours[k].areas()), np.sort(shapely.area(
            [shapely.Polygon(rings.points[a:b, :2]) for a, b in zip(rings.offsets[:-1], rings.offsets[1:], strict=True)])))


def test_blank_bands_are_not_traced() -> None:
    ours = band_boundaries(_rings_index(), 4, 1, frozenset({1, 3}))
    assert [b.rings for b in ours][1::2] == [0, 0] and all(b.rings > 0 for b in ours[0::2])


def test_every_vertex_lies_in_its_band_region() -> None:
    index = _rings_index()
    regions = band_boundaries(index, 4, 1)
    lines, band = hatch_lines(regions, _plan(spacing=[4.0, 6.0, 8.0, 10.0], angles=[0, 30, 60, 90]), 200)
    assert len(lines) > 50 and set(band.tolist()) == {0, 1, 2, 3}
    owner_band = band[lines.owner()]
    for k in range(4):
        pts = lines.points[owner_band == k, :2]
        grown = shapely.buffer(_even_odd(_traced(index, k)), 1e-6)  # the clip's own rounding
        assert shapely.contains_xy(grown, pts[:, 0], pts[:, 1]).all()
        # and on the raster: every vertex within a pixel of a pixel of band k
        ix = np.clip(np.floor(pts).astype(int), 0, 199)
        near = index == k
        near = near | np.roll(near, 1, 0) | np.roll(near, -1, 0) | np.roll(near, 1, 1) | np.roll(near, -1, 1)
        assert near[ix[:, 1], ix[:, 0]].all()


@pytest.mark.parametrize("angle", [0.1, 0.3, 0.8, 2.0])
def test_the_scanline_clip_draws_what_shapely_cuts(angle: float) -> None:
    """Against GEOS: the same lines intersected with the same region (holes, islands). The
    angles avoid lines lying along the traced outline's own edges (0, 45, 90°), where a
    line on the boundary is inside for GEOS and either side for the scanline."""
    rings = _traced(_rings_index(), 1)  # an annulus: a ring with a hole
    seg = clip_lines(Boundary.of_rings(rings), angle, 3.0, 200)
    region = _even_odd(rings)
    assert len(seg) > 40
    # every clipped piece lies in the region, and together they are shapely's cut of the lines
    mid = seg.mean(axis=1)
    assert shapely.contains_xy(shapely.buffer(region, 1e-6), mid[:, 0], mid[:, 1]).all()
    along = np.array([np.cos(angle), -np.sin(angle)])
    normal = np.array([-np.sin(angle), -np.cos(angle)])
    # every line g = m across the whole picture, from the definition g = (-x sin a + (H - y) cos a) / s
    m = np.arange(-200, 200)
    foot = (m * 3.0 - 200 * np.cos(angle))[:, None] * normal
    long = shapely.linestrings(np.stack([foot - 600 * along, foot + 600 * along], axis=1))
    ours = float(np.hypot(*(seg[:, 1] - seg[:, 0]).T).sum())
    theirs = float(shapely.length(shapely.intersection(long, region)).sum())
    assert ours == pytest.approx(theirs, rel=1e-6)


def test_lines_are_spacing_apart_at_their_angle() -> None:
    index = np.zeros((100, 100), np.int16)  # one band, the whole square
    lines, _ = hatch_lines(band_boundaries(index, 2, 1), _plan(bands=2, spacing=[5.0, 0.0], angles=[0, 0],
                                                            cross_from=0), 100)
    ys = np.sort(lines.points[lines.offsets[:-1], 1])
    assert np.allclose(np.diff(ys), 5.0)  # horizontal lines (angle 0), 5 px apart
    assert np.allclose(lines.points[lines.offsets[:-1], 1], lines.points[lines.offsets[1:] - 1, 1])


def test_a_cut_splits_a_band_so_no_line_crosses_it() -> None:
    index = np.zeros((100, 100), np.int16)
    cut = np.array([[[50.0, 0.0], [50.0, 100.0]]])  # a vertical contour through the middle
    lines, _ = hatch_lines(band_boundaries(cut_along(index, cut, 1), 2, 1),
                           _plan(bands=2, spacing=[5.0, 0.0], angles=[0, 0], cross_from=0), 100)
    crossing = shapely.intersects(shapely.linestrings([[50.0, -1.0], [50.0, 101.0]]),
                                  shapely.linestrings(lines.points[:, :2], indices=lines.owner()))
    assert not crossing.any()


def test_no_hatch_line_crosses_a_visible_silhouette_of_the_bunny(renderer, meshes_dir: Path) -> None:  # type: ignore[no-untyped-def]
    bunny = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    g = layers(parse(_svg(renderer, bunny, 512)))
    hatch = layer_lines(g["hatch"])
    silhouette = shapely.multilinestrings([shapely.linestrings(p) for p in layer_lines(g["silhouette"])])
    assert len(hatch) > 200
    # a hatch line may end near a silhouette (within its stroke), never run on across it
    crossing = [h for h in hatch if shapely.crosses(shapely.linestrings(h), silhouette)]
    assert not crossing, len(crossing)


def test_hatched_svg_is_deterministic_and_the_bunny_stays_under_20k_paths(renderer, meshes_dir: Path) -> None:  # type: ignore[no-untyped-def]
    bunny = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    first = _svg(renderer, bunny, 1024)
    assert first == _svg(renderer, bunny, 1024)
    hatch = layers(parse(first))["hatch"]
    assert 1000 < len(list(hatch)) <= 20_000


@pytest.mark.parametrize(("svg_fill", "layer"), [("none", None), ("raster", "fill")])
def test_hatch_lines_only_for_a_vector_fill(renderer, svg_fill: str, layer: str | None) -> None:  # type: ignore[no-untyped-def]
    svg = _svg(renderer, renderer.prepare(SPHERE.mesh), 128, output={
        "format": "svg", "width": 128, "height": 128, "svg_fill": svg_fill})
    g = layers(parse(svg))
    assert "hatch" not in g and (layer is None or layer in g)


def test_hatch_layer_takes_the_ink(renderer) -> None:  # type: ignore[no-untyped-def]
    svg = _svg(renderer, renderer.prepare(SPHERE.mesh), 128, fill={"mode": "hatch", "color": "#ff0000", "width": 2.0})
    g = layers(parse(svg))["hatch"]
    assert g.get("stroke") == "#ff0000" and g.get("stroke-width") == "2"

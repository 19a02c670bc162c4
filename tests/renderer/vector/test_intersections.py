"""Intersection lines: triangle–triangle crossings against analytic scenes (two boxes pushed
into each other, two overlapping spheres), none on closed meshes that do not cross, and the
visible sides drawn in PNG and SVG."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from meshgen import CUBE_CORNERS, CUBE_QUADS, obj_bytes, torus_obj, uv_sphere_obj
from oracles import project, samples_along
from svg_oracles import distance_to_segments, layer_lines, layers, parse

from api_schemas.request import RenderRequest
from renderer.features import compute_features
from renderer.intersections import intersection_segments
from renderer.mesh import Mesh, load_mesh

# A = [-1, 1]³; B = [0, 2] × [-0.5, 0.5]²: B pushed halfway into A's +x face. Their surfaces
# cross in the rectangle x = 1, |y|, |z| <= 0.5.
BOXES = obj_bytes(np.vstack([CUBE_CORNERS, CUBE_CORNERS * [1.0, 0.5, 0.5] + [1.0, 0.0, 0.0]]),
                  [list(q) for q in CUBE_QUADS] + [list(q + 8) for q in CUBE_QUADS])
SIDES = {  # the rectangle's sides, by the face of B that meets A there
    "y+": ([1.0, 0.5, -0.5], [1.0, 0.5, 0.5]), "y-": ([1.0, -0.5, -0.5], [1.0, -0.5, 0.5]),
    "z+": ([1.0, -0.5, 0.5], [1.0, 0.5, 0.5]), "z-": ([1.0, -0.5, -0.5], [1.0, 0.5, -0.5]),
}
SIZE = 256
CAMERA = {"azimuth": 35.0, "elevation": 25.0}  # eye toward +x, +y, +z: sides y+ and z+ seen


def _segments(mesh: Mesh) -> np.ndarray:
    f = compute_features(mesh)
    s = intersection_segments(mesh.vertices, mesh.faces, f.face_normals, f.edge_faces)
    out: np.ndarray = s.points[s.edges].astype(np.float64)
    return out


def test_two_boxes_cross_exactly_in_the_rectangle() -> None:
    seg = _segments(load_mesh(BOXES, "obj"))
    p = seg.reshape(-1, 3)
    assert np.allclose(p[:, 0], 1.0, atol=1e-6)
    assert np.allclose(np.abs(p[:, 1:]).max(axis=1), 0.5, atol=1e-6)  # on the rectangle's sides
    # each piece lies along one side, and together they cover the sides exactly once
    assert np.isclose(np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1).sum(), 4.0, atol=1e-5)


def test_overlapping_spheres_cross_in_their_circle() -> None:
    """Unit spheres 1 apart cross in the circle x = 0.5, radius sqrt(3)/2 (up to the chords)."""
    sphere = load_mesh(uv_sphere_obj(48, 96), "obj")
    v = np.vstack([sphere.vertices - [0.5, 0.0, 0.0], sphere.vertices + [0.5, 0.0, 0.0]])
    f = np.vstack([sphere.faces, sphere.faces + len(sphere.vertices)])
    p = _segments(load_mesh(obj_bytes(v, f), "obj")).reshape(-1, 3)
    assert len(p) > 100
    assert np.abs(p[:, 0]).max() < 0.01
    assert np.abs(np.hypot(p[:, 1], p[:, 2]) - np.sqrt(3) / 2).max() < 0.01
    angle = np.sort(np.arctan2(p[:, 2], p[:, 1]))
    assert np.diff(np.r_[angle, angle[0] + 2 * np.pi]).max() < 0.1  # all the way round


@pytest.mark.parametrize("data", [uv_sphere_obj(24, 48), torus_obj(64, 32)], ids=["sphere", "torus"])
def test_closed_meshes_that_do_not_cross_have_no_intersection_lines(data: bytes) -> None:
    assert len(_segments(load_mesh(data, "obj"))) == 0


def _render(renderer, fmt: str) -> Any:  # type: ignore[no-untyped-def]
    params = {"output": {"format": fmt, "width": SIZE, "height": SIZE, "antialias": 1}, "camera": CAMERA,
              "fill": {"mode": "flat", "color": "#ffffff"},
              "lines": {"silhouette": {"enabled": False}, "crease": {"enabled": False},
                        "boundary": {"enabled": False}, "hidden": {"mode": "faint", "color": "#0000ff", "width": 2.0},
                        "intersection": {"enabled": True, "color": "#ff0000", "width": 2.0}}}
    return renderer.render(renderer.load(BOXES, "obj"), RenderRequest.model_validate(params))


def _side_px(prov: dict[str, Any], side: str) -> np.ndarray:
    a, b = (np.array(p) for p in SIDES[side])
    return project(prov, np.array([a, b]), SIZE, SIZE)


def test_two_boxes_png_draws_the_visible_sides_of_the_rectangle(renderer) -> None:  # type: ignore[no-untyped-def]
    result = _render(renderer, "png")
    img = result.image.astype(int)
    red = (img[..., 0] > 150) & (img[..., 1] < 100) & (img[..., 2] < 100)
    blue = (img[..., 2] > 150) & (img[..., 0] < 100)
    for side, colour in (("y+", red), ("z+", red), ("y-", blue), ("z-", blue)):
        a, b = _side_px(result.provenance, side)
        xy = samples_along(a, b)
        hit = [colour[y - 1:y + 2, x - 1:x + 2].any() for x, y in xy]
        assert np.mean(hit) > 0.95, side
    seen = np.argwhere(red)[:, ::-1] + 0.5
    near = np.zeros(len(seen), bool)
    for side in ("y+", "z+"):
        a, b = _side_px(result.provenance, side)
        t = np.clip(((seen - a) @ (b - a)) / ((b - a) @ (b - a)), 0, 1)
        near |= np.linalg.norm(seen - (a + t[:, None] * (b - a)), axis=1) < 2.0
    assert near.all()  # red only on the visible sides


def test_two_boxes_svg_layers_the_visible_and_hidden_sides(renderer) -> None:  # type: ignore[no-untyped-def]
    result = _render(renderer, "svg")
    g = layers(parse(result.svg()))
    assert "intersection" in g
    for layer, sides in (("intersection", ("y+", "z+")), ("hidden", ("y-", "z-"))):
        drawn = layer_lines(g[layer])
        pts = np.vstack(drawn)
        segs = np.stack([_side_px(result.provenance, s) for s in sides])
        assert distance_to_segments(pts, segs).max() < 0.5, layer
        mine = np.concatenate([np.stack([p[:-1], p[1:]], axis=1) for p in drawn])
        for s in sides:
            a, b = _side_px(result.provenance, s)
            inner = a + (b - a) * np.linspace(0.05, 0.95, 30)[:, None]
            assert distance_to_segments(inner, mine).max() < 0.5, (layer, s)

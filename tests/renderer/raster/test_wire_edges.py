"""The polygon-offset wireframe inked by the fill (``renderer/raster/passes/wire_edges.py``).

Oracle: the same frame drawn by the two passes (fill, then every edge as a quad), with
``folds_wireframe`` patched off, and the frame without its wireframe. The tolerance the
one pass is held to (see the module): where the two passes put no ink it changes no byte;
it never puts more ink than they do (2 levels of rounding); it differs by more than those
2 levels only near a mesh vertex, where other faces' sides reach into a face (their round
caps at the shared vertex, sides of the faces beside it); and its quads are exactly the
silhouette, boundary and non-manifold edges, the sides it inks exactly the others.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from meshgen import obj_bytes, open_box_obj
from scipy.spatial import cKDTree

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.camera import View
from renderer.raster import frame
from renderer.raster.passes.wire_edges import WireSides
from renderer.silhouettes import silhouette_edges

SIZE = 320
ROUNDING = 2  # levels: the blend of a pixel's sides rounded once, not once per quad
# px from the nearest projected vertex within which another face's side may ink a pixel the
# one pass leaves lighter: the round caps reach a line's reach (1 px at width 1) past the
# vertex, the sides of the faces round it farther along sliver faces (measured: 2.35 px at
# most on the shared meshes at 320 px, 99 % within 1.4 px).
NEAR_VERTEX = 3.0


def _request(params: dict[str, Any], size: int = SIZE) -> RenderRequest:
    output = {"width": size, "height": size, "antialias": 1, **params.pop("output", {})}
    return RenderRequest.model_validate({**params, "output": output})


def _renders(renderer: Renderer, prepared: Any, params: dict[str, Any], monkeypatch: pytest.MonkeyPatch,
             size: int = SIZE) -> tuple[np.ndarray, np.ndarray, np.ndarray, View | None, list[WireSides]]:
    """(one pass, two passes, without the wireframe, the view, the splits made)."""
    wired = {**params, "lines": {**params.get("lines", {}), "wireframe": {"enabled": True, "width": 1.0}}}
    splits: list[WireSides] = []
    views: list[View] = []
    split = frame.split_wireframe

    def spy(p: Any, plan: Any) -> WireSides:
        views.append(plan.view)
        splits.append(split(p, plan))
        return splits[-1]

    with monkeypatch.context() as m:
        m.setattr(frame, "split_wireframe", spy)
        one = np.asarray(renderer.render(prepared, _request(dict(wired), size)).image).astype(int)
    with monkeypatch.context() as m:
        m.setattr(frame, "folds_wireframe", lambda *args: False)
        two = np.asarray(renderer.render(prepared, _request(dict(wired), size)).image).astype(int)
    bare = np.asarray(renderer.render(prepared, _request(dict(params), size)).image).astype(int)
    return one, two, bare, views[0] if views else None, splits


def _window_vertices(prepared: Any, view: View, size: int) -> np.ndarray:
    v = np.asarray(prepared.mesh.vertices, np.float64)
    clip = np.c_[v, np.ones(len(v))] @ np.asarray(view.mvp, np.float64).T
    ndc = clip[:, :2] / clip[:, 3:]
    return (ndc * 0.5 + 0.5) * size


def _assert_within_tolerance(one: np.ndarray, two: np.ndarray, bare: np.ndarray, prepared: Any,
                             view: View) -> tuple[int, int]:
    """The module's tolerance; returns (pixels more than rounding apart, ink pixels)."""
    inked = (two != bare).any(-1)
    # no ink where the two passes put none, byte for byte
    np.testing.assert_array_equal(one[~inked], bare[~inked])
    # never more ink (black lines: never darker) than the two passes
    assert (one >= two - ROUNDING).all()
    # more than rounding apart only near a vertex
    ys, xs = np.nonzero(np.abs(one - two).max(-1) > ROUNDING)
    far, _ = cKDTree(_window_vertices(prepared, view, SIZE)).query(np.c_[xs + 0.5, SIZE - ys - 0.5])
    assert far.max(initial=0.0) <= NEAR_VERTEX
    return len(xs), int(inked.sum())


CASES = [
    ("stanford-bunny.obj", {}),
    ("fandisk.obj", {}),
    ("stanford-bunny.obj", {"preset": "lambert", "camera": {"projection": "orthographic", "azimuth": 120}}),
    ("spot.obj", {"fill": {"mode": "gooch"}, "camera": {"elevation": -60}}),
]


@pytest.mark.parametrize(("mesh", "params"), CASES)
def test_one_pass_differs_from_the_two_passes_only_near_vertices(renderer: Renderer, meshes_dir: Any, mesh: str,
                                                                  params: dict[str, Any],
                                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    one, two, bare, view, _ = _renders(renderer, prepared, params, monkeypatch)
    assert view is not None, "the one-pass wireframe was not used"
    apart, inked = _assert_within_tolerance(one, two, bare, prepared, view)
    assert inked > 0.05 * SIZE * SIZE
    assert apart < 0.6 * inked  # the lines themselves are the two passes' lines


def test_the_quads_are_the_edges_without_a_face_each_side(renderer: Renderer, meshes_dir: Any,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    *_, view, splits = _renders(renderer, prepared, {}, monkeypatch, 96)
    assert view is not None
    f = prepared.features
    sil = silhouette_edges(f, prepared.centroids, view)
    singular = f.edges[f.edge_face_count != 2]
    want = {tuple(e) for e in np.sort(np.concatenate([sil, singular]), axis=1)}
    got = splits[0].quads
    assert {tuple(e) for e in np.sort(got, axis=1)} == want and len(got) == len(want)
    # a side is inked where its edge is manifold and not a silhouette: by both its faces
    inked = np.array([[(splits[0].sides[i] >> s) & 1 for s in range(3)] for i in range(len(f.face_sides))])
    contour = np.zeros(len(f.edges), bool)
    index = {tuple(e): i for i, e in enumerate(f.edges)}
    for e in got:
        contour[index[tuple(sorted(e))]] = True
    np.testing.assert_array_equal(inked.astype(bool), ~contour[f.face_sides])


def test_back_faces_seen_inside_an_open_box_ink_their_sides(renderer: Renderer,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    # looking into the box: its inner faces are back faces, drawn after the front ones
    prepared = renderer.load(open_box_obj(), "obj")
    params = {"preset": "lambert", "camera": {"elevation": 60, "azimuth": 30}}
    one, two, bare, view, splits = _renders(renderer, prepared, params, monkeypatch)
    assert view is not None and splits[0].sides.any()
    _assert_within_tolerance(one, two, bare, prepared, view)


def test_a_strip_seen_face_on_draws_the_two_passes_lines(renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    # two big triangles: one inner side (the diagonal: side 2 of the first, side 0 of the
    # second), four boundary quads; away from the corners every line pixel matches
    quad = obj_bytes(np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float), [[0, 1, 2], [0, 2, 3]])
    prepared = renderer.load(quad, "obj")
    one, two, bare, view, splits = _renders(renderer, prepared, {"preset": "lambert"}, monkeypatch)
    assert view is not None and len(splits[0].quads) == 4 and splits[0].sides.tolist() == [4, 1]
    apart, inked = _assert_within_tolerance(one, two, bare, prepared, view)
    assert inked > 4 * SIZE and apart < 40  # the corners and the diagonal's ends


@pytest.mark.parametrize("params", [
    {"lines": {"wireframe": {"enabled": True, "width": 2.0}}},  # wider than the fill can hold
    {"lines": {"wireframe": {"enabled": True}}, "output": {"antialias": 4}},
    {"lines": {"wireframe": {"enabled": True}, "halo": {"width": 3.0}}},
    {"lines": {"wireframe": {"enabled": True}, "silhouette": {"method": "texture"}}},
    {"lines": {"wireframe": {"enabled": True}}, "fill": {"mode": "none"}},
])
def test_other_frames_keep_the_two_passes(renderer: Renderer, meshes_dir: Any, params: dict[str, Any],
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / "fandisk.obj").read_bytes(), "fandisk.obj")
    split = frame.split_wireframe
    used: list[bool] = []

    def spy(p: Any, plan: Any) -> WireSides:
        used.append(True)
        return split(p, plan)

    monkeypatch.setattr(frame, "split_wireframe", spy)
    renderer.render(prepared, _request(dict(params), 128))
    assert not used

"""The polygon-offset wireframe inked by the fill (``renderer/raster/passes/wire_edges.py``).

Oracle: the same frame drawn by the two passes (fill, then every edge as a quad), with
``folds_wireframe`` patched off, and the frame without its wireframe. The tolerance the
one pass is held to (see the module): where the two passes put no ink it changes no byte;
it puts more ink than they do (by more than 2 levels of
rounding) in a few pixels, a few levels (CAP_*); it differs by more than those
2 levels only near a mesh vertex, where other faces' sides reach into a face (the sides
of the faces round the vertex, which it leaves lighter; the round caps it inks at the
corner's distance, which may take a little more ink where the two passes' caps failed the
depth test); and its quads are exactly the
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
# one pass leaves lighter: the sides of the faces round a vertex reach into a face as far as
# those faces stay narrower than the line's reach (1 px at width 1) from the vertex, farther
# at sharper corners (measured on the cases below at 320 px: at most 3.2 px, 99 % within
# 1.8 px; the shared meshes at 1024 px: at most 4.6 px, 99 % within 3.2 px).
NEAR_VERTEX = 4.0
# A corner's cap is inked once per other inked edge at its vertex, at the corner's distance
# (the nearest any edge through it can be); the two passes' quad of such an edge may fail
# the depth test there (its depth extrapolated past the vertex, behind a steep face), so a
# few pixels take more ink than they did: measured at most 53 pixels (0.07 % of the ink),
# 14 levels, on the shared meshes at 320 to 1024 px.
CAP_PIXELS = 0.002
CAP_LEVELS = 24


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
                             view: View, near_vertex: float | None = NEAR_VERTEX) -> tuple[int, int]:
    """The module's tolerance; returns (pixels more than rounding apart, ink pixels).
    ``near_vertex``: None for a mesh with corners of small angles (a face narrower than the
    line's reach for farther than that from its corner)."""
    inked = (two != bare).any(-1)
    # where the two passes put no ink: none, byte for byte, but a corner's cap where theirs
    # failed the depth test
    stray = (one != bare).any(-1) & ~inked
    assert stray.sum() <= CAP_PIXELS * inked.sum()
    # more ink (black lines: darker) than the two passes only there
    darker = (two - one).max(-1)
    assert (darker > ROUNDING).sum() <= CAP_PIXELS * inked.sum() and darker.max() <= CAP_LEVELS
    # more than rounding apart only near a vertex
    ys, xs = np.nonzero(np.abs(one - two).max(-1) > ROUNDING)
    if near_vertex is not None:
        far, _ = cKDTree(_window_vertices(prepared, view, SIZE)).query(np.c_[xs + 0.5, SIZE - ys - 0.5])
        assert far.max(initial=0.0) <= near_vertex
    return len(xs), int(inked.sum())


# (mesh, request, how near a vertex the pixels apart by more than rounding lie: None for the
# teapot, whose long faces meet in narrow corners and whose spout crosses its body)
CASES: list[tuple[str, dict[str, Any], float | None]] = [
    ("stanford-bunny.obj", {}, NEAR_VERTEX),
    ("fandisk.obj", {}, NEAR_VERTEX),
    ("stanford-bunny.obj", {"preset": "lambert", "camera": {"projection": "orthographic", "azimuth": 120}},
     NEAR_VERTEX),
    ("spot.obj", {"fill": {"mode": "gooch"}, "camera": {"elevation": -60}}, NEAR_VERTEX),
    ("teapot.obj", {"preset": "flat", "output": {"background": "transparent"}}, None),
]


@pytest.mark.parametrize(("mesh", "params", "near_vertex"), CASES)
def test_one_pass_differs_from_the_two_passes_only_near_vertices(renderer: Renderer, meshes_dir: Any, mesh: str,
                                                                  params: dict[str, Any], near_vertex: float | None,
                                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    one, two, bare, view, _ = _renders(renderer, prepared, params, monkeypatch)
    assert view is not None, "the one-pass wireframe was not used"
    apart, inked = _assert_within_tolerance(one, two, bare, prepared, view, near_vertex)
    assert inked > 0.05 * SIZE * SIZE
    # the lines themselves are the two passes' lines: apart by more than rounding in 9 % of
    # the ink pixels on the bunny, 6 % on fandisk, 15 % on the teapot (measured), where
    # its spout crosses the body a line's half lies over the other surface
    assert apart < 0.2 * inked


def test_the_quads_are_the_edges_without_a_face_each_side(renderer: Renderer, meshes_dir: Any,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / "fandisk.obj").read_bytes(), "fandisk.obj")
    size = 512
    *_, view, splits = _renders(renderer, prepared, {}, monkeypatch, size)
    assert view is not None
    f = prepared.features
    index = {tuple(e): i for i, e in enumerate(f.edges)}
    quad = np.zeros(len(f.edges), bool)
    for e in splits[0].quads:
        quad[index[tuple(e)]] = True
    assert quad.sum() == len(splits[0].quads)
    # the quads are the silhouette and singular edges, no more
    want = np.zeros(len(f.edges), bool)
    want[[index[tuple(e)] for e in silhouette_edges(f, prepared.centroids, view)]] = True
    want[f.edge_face_count != 2] = True
    np.testing.assert_array_equal(quad, want)
    assert 0 < want.sum() < 0.2 * len(f.edges)
    # each face inks exactly its other sides, and counts the inked edges at each corner
    texels = splits[0].sides
    inked = np.stack([(texels[:, 0] >> s) & 1 for s in range(3)], axis=1).astype(bool)
    np.testing.assert_array_equal(inked, ~quad[f.face_sides])
    at_vertex = np.zeros(len(prepared.mesh.vertices), int)
    for a, b in f.edges[~quad]:
        at_vertex[a] += 1
        at_vertex[b] += 1
    for face in range(0, len(f.face_sides), 97):
        for c in range(3):
            own = int(inked[face, c]) + int(inked[face, c - 1])
            assert texels[face, 1 + c] == at_vertex[prepared.mesh.faces[face, c]] - own


def test_back_faces_seen_inside_an_open_box_ink_their_sides(renderer: Renderer,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    # looking into the box: its inner faces are back faces, drawn after the front ones
    prepared = renderer.load(open_box_obj(), "obj")
    params = {"preset": "lambert", "camera": {"elevation": 60, "azimuth": 30}}
    one, two, bare, view, splits = _renders(renderer, prepared, params, monkeypatch)
    assert view is not None and splits[0].sides[:, 0].any()
    # the box's sides, seen steeply, narrow to their corners over many pixels: there the
    # two passes' line spills past the face beside it, the one pass's does not
    apart, inked = _assert_within_tolerance(one, two, bare, prepared, view, near_vertex=None)
    assert apart < 0.05 * inked


def test_a_strip_seen_face_on_draws_the_two_passes_lines(renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    # two big triangles: one inner side (the diagonal: side 2 of the first, side 0 of the
    # second), four boundary quads; away from the corners every line pixel matches
    quad = obj_bytes(np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float), [[0, 1, 2], [0, 2, 3]])
    prepared = renderer.load(quad, "obj")
    one, two, bare, view, splits = _renders(renderer, prepared, {"preset": "lambert"}, monkeypatch)
    assert view is not None and len(splits[0].quads) == 4 and splits[0].sides[:, 0].tolist() == [4, 1]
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

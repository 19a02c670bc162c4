"""Crease, boundary and object-space silhouette lines against independent oracles."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest
from meshgen import CUBE_CORNERS, CUBE_QUAD_NORMALS, cube_obj
from oracles import cube_edges as _cube_edges
from oracles import dark, dilate, outline, project, samples_along

SIZE = 256
BASE = {"output": {"width": SIZE, "height": SIZE, "antialias": 1}}
FLAT_WHITE = {"mode": "flat", "color": "#ffffff"}
NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}


@pytest.mark.parametrize("azimuth,elevation", [(35.0, 25.0), (-120.0, -30.0)])
def test_cube_visible_edges_are_drawn_and_hidden_ones_not(scene, azimuth: float, elevation: float) -> None:  # type: ignore[no-untyped-def]
    s = scene(cube_obj(2.0), "obj")
    image, prov = s.render({
        **BASE,
        "camera": {"azimuth": azimuth, "elevation": elevation, "projection": "orthographic"},
        "fill": FLAT_WHITE,
        "lines": {**NO_LINES, "crease": {"enabled": True, "angle": 60.0, "width": 3.0}},
    })
    eye_dir = np.array(prov["view"])[2, :3]  # view-space +z in mesh coordinates: toward the eye
    ink = dark(image)
    corners = project(prov, CUBE_CORNERS, SIZE, SIZE)
    visible_ink = np.zeros_like(ink)
    kinds = {"visible": 0, "hidden": 0}
    for a, b, quads in _cube_edges():
        seen = any(CUBE_QUAD_NORMALS[q] @ eye_dir > 0 for q in quads)
        pts = samples_along(corners[a], corners[b])
        on_ink = ink[pts[:, 1], pts[:, 0]]
        if seen:
            kinds["visible"] += 1
            assert dilate(ink, 1)[pts[:, 1], pts[:, 0]].all(), f"visible edge {a}-{b} not drawn"
            visible_ink[pts[:, 1], pts[:, 0]] = True
        else:
            kinds["hidden"] += 1
            # A hidden edge may cross visible ones in the image; elsewhere it must not show.
            away = ~dilate(visible_ink | _near_visible(corners, eye_dir), 4)[pts[:, 1], pts[:, 0]]
            assert not on_ink[away].any(), f"hidden edge {a}-{b} drawn"
    assert kinds == {"visible": 9, "hidden": 3}
    # Nothing but edges is dark: every ink pixel lies near a visible edge.
    assert (ink & ~dilate(_near_visible(corners, eye_dir), 3)).sum() == 0


def _near_visible(corners: np.ndarray, eye_dir: np.ndarray) -> np.ndarray:
    mask = np.zeros((SIZE, SIZE), bool)
    for a, b, quads in _cube_edges():
        if any(CUBE_QUAD_NORMALS[q] @ eye_dir > 0 for q in quads):
            pts = samples_along(corners[a], corners[b], n=400, trim=0.0)
            pts = np.clip(pts, 0, SIZE - 1)
            mask[pts[:, 1], pts[:, 0]] = True
    return mask


def test_crease_angle_changes_line_pixels_monotonically_on_fandisk(scene) -> None:  # type: ignore[no-untyped-def]
    s = scene("fandisk.obj")
    counts = []
    for angle in (5.0, 20.0, 40.0, 60.0, 90.0, 150.0):
        image, _ = s.render({**BASE, "fill": FLAT_WHITE,
                             "lines": {**NO_LINES, "crease": {"enabled": True, "angle": angle}}})
        counts.append(int(dark(image).sum()))
    assert all(a >= b for a, b in pairwise(counts)), counts
    assert counts[0] > counts[3] > counts[4] > counts[5] == 0, counts


@pytest.mark.parametrize("mesh", ["stanford-bunny.obj", "spot.obj"])
def test_silhouette_covers_the_outline_of_the_mask(scene, mesh: str) -> None:  # type: ignore[no-untyped-def]
    s = scene(mesh)
    fill_only, _ = s.render({**BASE, "output": {**BASE["output"], "background": "transparent"},
                             "fill": FLAT_WHITE, "lines": NO_LINES})
    rim = outline(fill_only[..., 3] > 0)
    lined, _ = s.render({**BASE, "fill": FLAT_WHITE,
                         "lines": {**NO_LINES, "silhouette": {"enabled": True, "width": 2.0}}})
    covered = dilate(dark(lined), 1)[rim]
    assert covered.mean() > 0.97, f"only {covered.mean():.1%} of the outline has a silhouette line"


def test_boundary_lines_show_the_bunny_holes_and_none_on_closed_spot(scene) -> None:  # type: ignore[no-untyped-def]
    red = {**NO_LINES, "boundary": {"enabled": True, "color": "#ff0000", "width": 2.0}}
    view = {"camera": {"elevation": -60.0}}  # from below: the bunny's holes are in its base
    counts = {}
    for mesh in ("stanford-bunny.obj", "spot.obj"):
        image, _ = scene(mesh).render({**BASE, **view, "fill": FLAT_WHITE, "lines": red})
        r, g, b = (image[..., i].astype(int) for i in range(3))
        counts[mesh] = int(((r > 150) & (g < 100) & (b < 100)).sum())
    assert counts["spot.obj"] == 0
    assert counts["stanford-bunny.obj"] > 50

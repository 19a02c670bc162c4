"""Wireframe methods, hidden-line modes and haloing against analytic oracles."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from meshgen import CUBE_CORNERS, CUBE_QUAD_NORMALS, cube_obj, obj_bytes, uv_sphere_obj
from oracles import cube_edges as _cube_edges
from oracles import dark, dilate, outline, project, samples_along

from renderer.errors import LimitExceeded

NO_LINES: dict[str, Any] = {"silhouette": {"enabled": False}, "crease": {"enabled": False},
                            "boundary": {"enabled": False}}
WHITE = {"mode": "flat", "color": "#ffffff"}


def _grid_obj(n: int = 4) -> bytes:
    xs = np.linspace(-1, 1, n + 1)
    vertices = np.array([[x, 0.0, z] for z in xs for x in xs])
    faces = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            faces += [[a, a + 1, a + n + 2], [a, a + n + 2, a + n + 1]]
    return obj_bytes(vertices, faces)


def test_cube_dashed_hidden_edges(scene) -> None:  # type: ignore[no-untyped-def]
    size = 320
    image, prov = scene(cube_obj(2.0), "obj").render({
        "output": {"width": size, "height": size, "antialias": 1},
        "camera": {"azimuth": 35.0, "elevation": 25.0, "projection": "orthographic"},
        "fill": {"mode": "none"},
        "lines": {**NO_LINES, "crease": {"enabled": True, "width": 2.0},
                  "hidden": {"mode": "dashed", "color": "#ff0000", "width": 2.0, "dash": 8.0}},
    })
    eye = np.array(prov["view"])[2, :3]
    corners = project(prov, CUBE_CORNERS, size, size)
    r, g, b = (image[..., i].astype(int) for i in range(3))
    red = (r > 200) & (g < 120) & (b < 120)
    black = dark(image)
    visible_mask = np.zeros((size, size), bool)
    kinds = []
    for a, bb, quads in _cube_edges():
        if any(CUBE_QUAD_NORMALS[q] @ eye > 0 for q in quads):
            pts = samples_along(corners[a], corners[bb], n=400, trim=0.0)
            visible_mask[pts[:, 1], pts[:, 0]] = True
    near_visible = dilate(visible_mask, 5)
    for a, bb, quads in _cube_edges():
        pts = samples_along(corners[a], corners[bb], n=200, trim=0.1)
        if any(CUBE_QUAD_NORMALS[q] @ eye > 0 for q in quads):
            kinds.append("solid")
            assert dilate(black, 1)[pts[:, 1], pts[:, 0]].all(), f"visible edge {a}-{bb} broken"
        else:
            kinds.append("dashed")
            keep = ~near_visible[pts[:, 1], pts[:, 0]]
            on = dilate(red, 1)[pts[:, 1], pts[:, 0]][keep]
            changes = int(np.count_nonzero(np.diff(on.astype(int))))
            assert 0.3 < on.mean() < 0.8 and changes >= 4, f"hidden edge {a}-{bb} not dashed"
    assert sorted(kinds) == ["dashed"] * 3 + ["solid"] * 9
    # Nothing else is drawn: every ink pixel is near a projected edge.
    all_edges = np.zeros((size, size), bool)
    for a, bb, _ in _cube_edges():
        pts = np.clip(samples_along(corners[a], corners[bb], n=400, trim=0.0), 0, size - 1)
        all_edges[pts[:, 1], pts[:, 0]] = True
    assert ((red | black) & ~dilate(all_edges, 3)).sum() == 0


def _wire(scene, method: str, **lines: Any) -> tuple[np.ndarray, dict[str, Any], Any]:  # type: ignore[no-untyped-def]
    s = scene(uv_sphere_obj(12, 24), "obj")
    image, prov = s.render({
        "output": {"width": 256, "height": 256, "antialias": 1}, "fill": WHITE,
        "lines": {**NO_LINES, "wireframe": {"enabled": True, "method": method, "width": 2.0}, **lines},
    })
    return image, prov, s


def test_three_wireframe_methods_agree_on_where_lines_are(scene) -> None:  # type: ignore[no-untyped-def]
    masks = {m: dark(_wire(scene, m)[0], 128) for m in ("polygon_offset", "stencil", "texture")}
    ref = masks["polygon_offset"]
    for method in ("stencil", "texture"):
        other = masks[method]
        iou = (ref & other).sum() / (ref | other).sum()
        near = dilate(ref, 1)[other].mean()  # other's line pixels within 1 px of the reference's
        assert iou > 0.5 and near > 0.95, f"{method}: IoU {iou:.2f}, within 1 px {near:.2%}"


def _grazing_interior_coverage(scene, method: str, offset: dict[str, float]) -> float:  # type: ignore[no-untyped-def]
    s = scene(_grid_obj(4), "obj")
    size = 512
    image, prov = s.render({
        "output": {"width": size, "height": size, "antialias": 1},
        "camera": {"elevation": 8.0, "azimuth": 30.0, "margin": 1.0}, "fill": WHITE,
        "lines": {**NO_LINES, "offset": offset,
                  "wireframe": {"enabled": True, "method": method, "width": 2.0}},
    })
    feats = s.prepared.features
    points = project(prov, np.asarray(s.prepared.mesh.vertices, float), size, size)
    ink = dark(image, 128)
    interior = feats.edges[feats.edge_face_count == 2]
    return float(np.mean([ink[p[:, 1], p[:, 0]].mean()
                          for p in (samples_along(points[a], points[b], 60, 0.1) for a, b in interior)]))


def test_stencil_has_no_z_fighting_gaps_where_a_tiny_polygon_offset_does(scene) -> None:  # type: ignore[no-untyped-def]
    # Seen: with no offset at 8° the polygon-offset wireframe keeps about half of each
    # interior edge (z-fighting stipple), the stencil one about 90% (a polygon's outline
    # never fights its own fill; the half of a 2 px stroke over an earlier-drawn
    # neighbour still meets that neighbour's depth), the texture one all of it.
    tiny = {"factor": 0.0, "units": 0.0}
    stencil = _grazing_interior_coverage(scene, "stencil", tiny)
    offset = _grazing_interior_coverage(scene, "polygon_offset", tiny)
    assert stencil > 0.85 and offset < 0.7 and stencil - offset > 0.25, (stencil, offset)
    assert _grazing_interior_coverage(scene, "texture", tiny) > 0.97
    # The default offset (factor 1 per pixel of line reach) fixes both on the same scene.
    default = {"factor": 1.0, "units": 1.0}
    assert _grazing_interior_coverage(scene, "polygon_offset", default) > 0.97
    assert _grazing_interior_coverage(scene, "stencil", default) > 0.97


def test_stencil_method_is_capped_by_face_count(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    from api_schemas.request import RenderRequest

    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "bunny.obj")
    request = RenderRequest.model_validate({"lines": {"wireframe": {"enabled": True, "method": "stencil"}}})
    with pytest.raises(LimitExceeded, match=r"69,451.*polygon_offset.*texture"):
        renderer.render(prepared, request)


def _two_segments() -> bytes:
    """Two long thin triangles crossing in x/y: one near (z = 0.5), one far (z = -0.5)."""
    t = 0.004
    vertices = np.array([
        [-1, 0, 0.5], [1, 0, 0.5], [1, t, 0.5],      # horizontal, near
        [0, -1, -0.5], [0, 1, -0.5], [t, 1, -0.5],   # vertical, far
    ], float)
    return obj_bytes(vertices, [[0, 1, 2], [3, 4, 5]])


def _halo_render(scene, halo: dict[str, Any]) -> np.ndarray:  # type: ignore[no-untyped-def]
    image, _ = scene(_two_segments(), "obj").render({
        "output": {"width": 200, "height": 200, "antialias": 1},
        "camera": {"azimuth": 0.0, "elevation": 0.0, "projection": "orthographic", "margin": 1.2},
        "fill": {"mode": "none"},
        "lines": {**NO_LINES, "wireframe": {"enabled": True, "width": 2.0},
                  "hidden": {"mode": "show", "color": "#000000", "width": 2.0}, "halo": halo},
    })
    return dark(image, 128)


def test_halo_cuts_the_farther_line_around_the_crossing(scene) -> None:  # type: ignore[no-untyped-def]
    halo_px = 5.0
    ink = _halo_render(scene, {"width": halo_px})
    plain = _halo_render(scene, {"width": 0.0})
    col = np.argmax(ink.sum(axis=0))  # the vertical (far) line's column
    row = np.argmax(ink.sum(axis=1))  # the horizontal (near) line's row
    vertical = ink[:, col - 1 : col + 2].any(axis=1)
    gap = np.flatnonzero(~vertical[60:140]) + 60
    assert plain[:, col - 1 : col + 2].any(axis=1)[60:140].all(), "without halo the far line is whole"
    assert len(gap) > 0 and gap.min() < row < gap.max()
    # Gap ≈ near line width (2) + 2 × halo, give or take a pixel of antialiasing.
    assert abs(len(gap) - (2 + 2 * halo_px)) <= 3, len(gap)
    near = ink[row - 1 : row + 2, :].any(axis=0)
    assert near[30:170].all(), "the nearer line is unbroken"


@pytest.mark.parametrize("mesh", ["spot.obj", "stanford-bunny.obj"])
def test_halo_does_not_cut_the_outline_of_a_scanned_mesh(scene, mesh) -> None:  # type: ignore[no-untyped-def]
    """The halo preset on organic meshes: the outer outline (the fill mask's rim, within
    1 px) keeps at least 97 % of the ink it has without halos; its fragments zig-zag in
    depth along the rim and must not cut each other."""
    s = scene(mesh)
    out = {"width": 512, "height": 512}
    mask, _ = s.render({"output": {**out, "background": "transparent"}, "fill": {"mode": "flat"},
                        "lines": {**NO_LINES, "silhouette": {"enabled": False}}})
    rim = dilate(outline(mask[..., 3] > 0), 1)
    haloed, _ = s.render({"preset": "halo", "output": out})
    plain, _ = s.render({"preset": "halo", "output": out, "lines": {"halo": {"width": 0.0}}})
    kept = (dark(haloed, 128) & rim).sum() / (dark(plain, 128) & rim).sum()
    assert kept >= 0.97, kept


def test_halo_shortening_keeps_corners(scene) -> None:  # type: ignore[no-untyped-def]
    def corner_ink(halo: dict[str, Any]) -> int:
        image, prov = scene(cube_obj(2.0), "obj").render({
            "output": {"width": 256, "height": 256, "antialias": 1},
            "camera": {"azimuth": 35.0, "elevation": 25.0},
            "fill": {"mode": "none"},
            "lines": {**NO_LINES, "crease": {"enabled": True, "width": 2.0},
                      "hidden": {"mode": "show", "color": "#000000", "width": 2.0}, "halo": halo},
        })
        # The corner nearest the eye: its three edges are all visible and recede in depth,
        # so each one's thick line would cut the other two there without shortening.
        eye = np.linalg.inv(np.array(prov["view"]))[:3, 3]
        nearest = CUBE_CORNERS[np.argmin(np.linalg.norm(CUBE_CORNERS - eye, axis=1))]
        x, y = project(prov, nearest[None, :], 256, 256)[0]
        ink = dark(image, 128)
        yy, xx = np.mgrid[:256, :256]
        return int(ink[(xx - x) ** 2 + (yy - y) ** 2 <= 64].sum())

    plain = corner_ink({"width": 0.0})
    shortened = corner_ink({"width": 4.0, "shorten": True})
    cut = corner_ink({"width": 4.0, "shorten": False})
    assert shortened > 0.9 * plain and cut < 0.7 * plain, (plain, shortened, cut)

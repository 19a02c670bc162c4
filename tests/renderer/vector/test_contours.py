"""Smooth contours (Hertzmann & Zorin): the zero set of interpolated n·v, against analytic
contours of a sphere and a torus, and the zig-zag of scanned meshes measured as turning."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from meshgen import open_box_obj, torus_obj, torus_point, uv_sphere_obj
from oracles import dark, dilate, outline, project
from scipy.spatial import cKDTree
from svg_oracles import layer_lines, layers, parse

from api_schemas.request import RenderRequest
from renderer.contours import face_edges, zero_set
from renderer.features import compute_features
from renderer.mesh import load_mesh

SIZE = 256
BUNNY = "stanford-bunny.obj"
NO_OTHER = {"crease": {"enabled": False}, "boundary": {"enabled": False}}


def _request(method: str, fmt: str, camera: dict[str, Any] | None = None, size: int = SIZE) -> dict[str, Any]:
    return {"output": {"format": fmt, "width": size, "height": size},
            "fill": {"mode": "flat", "color": "#ffffff"},
            "camera": camera or {"azimuth": 30.0, "elevation": 20.0},
            "lines": {**NO_OTHER, "silhouette": {"method": method, "width": 2.0}}}


def _eye(provenance: dict[str, Any]) -> np.ndarray:
    view = np.array(provenance["view"])
    eye: np.ndarray = -view[:3, :3].T @ view[:3, 3]
    return eye


def _sphere_contour(provenance: dict[str, Any], n: int = 4000) -> np.ndarray:
    """(n, 2) pixels of the unit sphere's true contour: the circle where the eye's tangent
    cone touches it (centre c·R²/d² toward the eye, radius R·sqrt(1 - R²/d²))."""
    eye = _eye(provenance)
    d = np.linalg.norm(eye)
    axis = eye / d
    centre, radius = axis / d, np.sqrt(1 - 1 / d**2)
    a = np.cross(axis, [0.0, 0.0, 1.0] if abs(axis[2]) < 0.9 else [1.0, 0.0, 0.0])
    a /= np.linalg.norm(a)
    b = np.cross(axis, a)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)[:, None]
    circle = centre + radius * (np.cos(t) * a + np.sin(t) * b)
    return project(provenance, circle, SIZE, SIZE)


def _torus_contour(provenance: dict[str, Any], major: float = 1.0, minor: float = 0.4) -> np.ndarray:
    """Pixels of the torus's true contour, n(u, v)·(eye - p(u, v)) = 0, found per u by sign
    changes over a fine v grid (linear root between samples 1e-3 rad apart)."""
    eye = _eye(provenance)
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 2000), np.linspace(0, 2 * np.pi, 6000), indexing="ij")
    normal = np.stack([np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)], axis=-1)
    g = np.einsum("ijk,ijk->ij", normal, eye - torus_point(u, v, major, minor))
    i, j = np.nonzero(np.sign(g[:, :-1]) != np.sign(g[:, 1:]))
    t = g[i, j] / (g[i, j] - g[i, j + 1])
    root = v[i, j] + t * (v[i, j + 1] - v[i, j])
    return project(provenance, torus_point(u[i, 0], root, major, minor), SIZE, SIZE)


def _svg_points(renderer, data: bytes, params: dict[str, Any]) -> tuple[np.ndarray, dict[str, Any]]:  # type: ignore[no-untyped-def]
    result = renderer.render(renderer.load(data, "obj"), RenderRequest.model_validate(params))
    lines = layer_lines(layers(parse(result.svg()))["silhouette"])
    return np.vstack(lines), result.provenance


def test_zero_set_of_a_linear_scalar_is_its_exact_line() -> None:
    """g = x - 0.3 over a triangulated grid: every segment point has x = 0.3, one segment
    per crossed face, each point shared by the two faces on its edge."""
    xs = np.linspace(0, 1, 11)
    x, y = np.meshgrid(xs, xs, indexing="ij")
    v = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    quads = [(i * 11 + j, (i + 1) * 11 + j, (i + 1) * 11 + j + 1, i * 11 + j + 1) for i in range(10) for j in range(10)]
    lines = "".join(f"v {a} {b} {c}\n" for a, b, c in v) + "".join(f"f {a + 1} {b + 1} {c + 1} {d + 1}\n" for a, b, c, d in quads)
    mesh = load_mesh(lines.encode(), "obj")
    features = compute_features(mesh)
    sides = face_edges(mesh.faces, features.edges, len(mesh.vertices))
    seg = zero_set(mesh.vertices, features, sides, mesh.vertices[:, 0].astype(np.float64) - 0.3)
    assert np.allclose(seg.points[:, 0], 0.3, atol=1e-6)
    assert len(seg.edges) == 20  # the column of 10 quads (20 triangles) straddling x = 0.3
    assert np.bincount(seg.edges.ravel()).max() == 2  # a chain: inner points on two segments
    assert len(seg.points) == 21  # one point per crossed edge: 11 along y, 10 diagonals


def test_face_edges_name_each_faces_three_sides() -> None:
    mesh = load_mesh(uv_sphere_obj(6, 8), "obj")
    features = compute_features(mesh)
    sides = face_edges(mesh.faces, features.edges, len(mesh.vertices))
    got = np.sort(features.edges[sides].reshape(len(mesh.faces), -1), axis=1)
    f = mesh.faces
    want = np.sort(np.stack([f[:, 0], f[:, 1], f[:, 1], f[:, 2], f[:, 2], f[:, 0]], axis=1), axis=1)
    assert (got == want).all()


@pytest.mark.parametrize("source", ["sphere", "open box", "fan", "bunny"])
def test_features_carry_each_faces_sides_as_the_edge_search_finds_them(source: str, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    # the sides come out of the edge sort (features._edges) for free; the oracle is the
    # search of each side's key among the sorted edges (face_edges), on a closed mesh, one
    # with boundaries, a non-manifold fan (three faces on one edge) and a scan
    if source == "fan":
        obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"
    elif source == "bunny":
        obj = (meshes_dir / BUNNY).read_bytes()
    else:
        obj = uv_sphere_obj(6, 8) if source == "sphere" else open_box_obj()
    mesh = load_mesh(obj, "obj")
    features = compute_features(mesh)
    want = face_edges(mesh.faces, features.edges, len(mesh.vertices))
    assert features.face_sides.dtype == np.int32 and features.face_sides.shape == (len(mesh.faces), 3)
    assert features.face_sides.tobytes() == want.tobytes()


@pytest.mark.parametrize("camera", [{"azimuth": 30.0, "elevation": 20.0}, {"azimuth": 0.0, "elevation": 75.0}])
def test_sphere_smooth_contour_lies_on_the_true_contour_and_covers_it(renderer, camera) -> None:  # type: ignore[no-untyped-def]
    points, prov = _svg_points(renderer, uv_sphere_obj(48, 96), _request("smooth", "svg", camera))
    truth = _sphere_contour(prov)
    assert cKDTree(truth).query(points[:, :2])[0].max() < 0.5
    # the whole circle is drawn: every true contour point near a drawn one
    dense = np.vstack([np.linspace(a, b, 8) for a, b in zip(points[:-1], points[1:], strict=True)])
    assert cKDTree(dense).query(truth)[0].max() < 1.0


def test_torus_smooth_contour_lies_within_half_a_pixel_of_the_true_contour(renderer) -> None:  # type: ignore[no-untyped-def]
    points, prov = _svg_points(renderer, torus_obj(), _request("smooth", "svg", {"azimuth": 20.0, "elevation": 35.0}))
    assert len(points) > 100
    assert cKDTree(_torus_contour(prov)).query(points)[0].max() < 0.5


def test_smooth_contour_png_ink_is_on_the_sphere_contour(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load(uv_sphere_obj(48, 96), "obj")
    result = renderer.render(prepared, RenderRequest.model_validate(_request("smooth", "png")))
    ink = dark(result.image, 128)
    truth = _sphere_contour(result.provenance)
    on = np.zeros_like(ink)
    px = np.clip(np.floor(truth).astype(int), 0, SIZE - 1)
    on[px[:, 1], px[:, 0]] = True
    assert ink[on].mean() > 0.95  # the contour is inked all round
    assert not (ink & ~dilate(on, 2)).any()  # and nothing else (2 px wide line)


def _turning(lines: list[np.ndarray], min_points: int = 8) -> float:
    """Total absolute turning (radians) along the polylines of at least ``min_points``."""
    total = 0.0
    for p in lines:
        if len(p) < min_points:
            continue
        d = np.diff(p, axis=0)
        d = d[np.hypot(d[:, 0], d[:, 1]) > 1e-9]
        ang = np.arctan2(d[:, 1], d[:, 0])
        total += float(np.abs(np.angle(np.exp(1j * np.diff(ang)))).sum())
    return total


def test_bunny_smooth_contour_turns_less_than_half_the_object_space_outline(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    """The zig-zag of the object-space outline along mesh edges, measured as total turning
    of the whole curves (``hidden.mode = show``: before visibility, which cuts both into
    pieces of its own); the smooth contour still covers the outer outline (the fill mask's
    rim)."""
    prepared = renderer.load((meshes_dir / BUNNY).read_bytes(), BUNNY)
    turning, lines = {}, {}
    for method in ("object_space", "smooth"):
        whole = _request(method, "svg", size=512)
        whole["lines"]["hidden"] = {"mode": "show"}
        svg = renderer.render(prepared, RenderRequest.model_validate(whole)).svg()
        turning[method] = _turning(layer_lines(layers(parse(svg))["silhouette"]))
        svg = renderer.render(prepared, RenderRequest.model_validate(_request(method, "svg", size=512))).svg()
        lines[method] = layer_lines(layers(parse(svg))["silhouette"])
    assert turning["smooth"] < 0.5 * turning["object_space"], turning
    mask = {"output": {"width": 512, "height": 512, "background": "transparent"}, "camera": _request("", "png")["camera"],
            "fill": {"mode": "flat"}, "lines": {**NO_OTHER, "silhouette": {"enabled": False}}}
    rim = outline(renderer.render(prepared, RenderRequest.model_validate(mask)).image[..., 3] > 0)
    drawn = np.vstack([np.linspace(a, b, 6) for p in lines["smooth"] for a, b in zip(p[:-1], p[1:], strict=True)])
    assert (cKDTree(drawn).query(np.argwhere(rim)[:, ::-1] + 0.5)[0] < 1.5).mean() > 0.97


def _two_spheres() -> bytes:
    """Unit spheres at the origin and at z = -4, behind it seen from +z."""
    near = load_mesh(uv_sphere_obj(32, 64), "obj")
    v = np.vstack([near.vertices, near.vertices + [0.0, 0.0, -4.0]])
    f = np.vstack([near.faces, near.faces + len(near.vertices)])
    return ("".join(f"v {a} {b} {c}\n" for a, b, c in v) + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f)).encode()


@pytest.mark.parametrize("fmt", ["svg", "png"])
def test_smooth_contour_behind_a_nearer_surface_is_hidden(renderer, fmt) -> None:  # type: ignore[no-untyped-def]
    """The far sphere's contour (smaller on screen, inside the near one's disc) is hidden where the
    near sphere covers it, drawn elsewhere: the pull toward the eye does not see through."""
    camera = {"eye": [0.0, 0.0, 10.0], "target": [0.0, 0.0, 0.0]}
    params = _request("smooth", fmt, camera)
    params["lines"]["hidden"] = {"mode": "dashed"}
    result = renderer.render(renderer.load(_two_spheres(), "obj"), RenderRequest.model_validate(params))
    near_px = project(result.provenance, np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), SIZE, SIZE)
    far_px = project(result.provenance, np.array([[0.0, 0.0, -4.0], [1.0, 0.0, -4.0]]), SIZE, SIZE)
    centre = near_px[0]
    r_near = np.linalg.norm(near_px[1] - centre)
    r_far = np.linalg.norm(far_px[1] - far_px[0])
    assert r_far < r_near - 4  # the far contour lies inside the near sphere's disc
    if fmt == "svg":
        g = layers(parse(result.svg()))
        seen = np.vstack(layer_lines(g["silhouette"]))
        hidden = np.vstack(layer_lines(g["hidden"]))
        assert np.abs(np.linalg.norm(seen - centre, axis=1) - r_near).max() < 1.0  # only the near rim
        assert np.abs(np.linalg.norm(hidden - centre, axis=1) - r_far).max() < 1.0  # the far one hidden
    else:
        ink = dark(result.image, 60)
        yy, xx = np.nonzero(ink)
        r = np.hypot(xx + 0.5 - centre[0], yy + 0.5 - centre[1])
        assert (np.abs(r - r_near) < 2.5).mean() > 0.99  # black ink only on the near rim


@pytest.mark.parametrize("light", [{"direction": [1.0, 0.3, 0.2], "space": "world"},
                                   {"direction": [-0.45, 0.6, 1.0], "space": "view"}])
def test_sphere_light_contour_is_the_great_circle_facing_away_from_the_light(renderer, light) -> None:  # type: ignore[no-untyped-def]
    """n·l = 0 on a sphere: the great circle perpendicular to l, its visible half drawn."""
    params = _request("object_space", "svg")
    params["lines"] = {**NO_OTHER, "silhouette": {"enabled": False},
                       "light_contour": {"enabled": True, "width": 1.5}}
    params["light"] = light
    result = renderer.render(renderer.load(uv_sphere_obj(48, 96), "obj"), RenderRequest.model_validate(params))
    prov = result.provenance
    l_dir = np.array(light["direction"]) / np.linalg.norm(light["direction"])
    if light["space"] == "view":
        l_dir = np.array(prov["view"])[:3, :3].T @ l_dir
    a = np.cross(l_dir, [0.0, 0.0, 1.0])
    a /= np.linalg.norm(a)
    b = np.cross(l_dir, a)
    t = np.linspace(0, 2 * np.pi, 4000, endpoint=False)[:, None]
    circle = np.cos(t) * a + np.sin(t) * b
    toward_eye = _eye(prov)[None, :] - circle
    front = np.einsum("ij,ij->i", circle, toward_eye) > 0.05  # the circle's visible part, clear of the rim
    truth = project(prov, circle, SIZE, SIZE)
    drawn = np.vstack(layer_lines(layers(parse(result.svg()))["light_contour"]))
    assert cKDTree(truth).query(drawn)[0].max() < 0.5
    dense = np.vstack([np.linspace(p, q, 8) for p, q in zip(drawn[:-1], drawn[1:], strict=True)])
    assert cKDTree(dense).query(truth[front])[0].max() < 1.0  # all of the visible half
    png = dict(params, output={**params["output"], "format": "png"})
    image = renderer.render(renderer.load(uv_sphere_obj(48, 96), "obj"), RenderRequest.model_validate(png)).image
    ink = np.argwhere(dark(image, 128))[:, ::-1] + 0.5
    assert cKDTree(truth).query(ink)[0].max() < 2.0  # the PNG draws it there too, and nothing else


def test_zero_set_of_a_random_field_puts_one_point_per_crossed_edge_and_one_segment_per_crossed_face(
        meshes_dir: Any) -> None:
    mesh = load_mesh((meshes_dir / BUNNY).read_bytes(), BUNNY)
    features = compute_features(mesh)
    sides = face_edges(mesh.faces, features.edges, len(mesh.vertices))
    g = np.random.default_rng(3).normal(size=len(mesh.vertices)) + 0.2
    seg = zero_set(mesh.vertices, features, sides, g, mesh.faces)
    # oracle, per face by its corners: a sign change between corners k and k + 1 crosses
    # side k at t = g_a / (g_a - g_b) from its lower vertex a
    corner = g[mesh.faces] >= 0
    crossed = corner != np.roll(corner, -1, axis=1)
    want_faces = np.flatnonzero(crossed.any(axis=1))
    assert np.array_equal(seg.faces[:, 0], want_faces) and (seg.faces[:, 1] == -1).all()
    e = features.edges
    want_edges = np.unique(sides[crossed])
    a, b = e[want_edges, 0], e[want_edges, 1]
    t = g[a] / (g[a] - g[b])
    want_points = mesh.vertices[a] + (mesh.vertices[b] - mesh.vertices[a]) * t[:, None]
    assert np.allclose(seg.points, want_points, atol=1e-6)
    assert np.array_equal(np.sort(seg.edges, axis=1),
                          np.sort(np.searchsorted(want_edges, sides[want_faces][crossed[want_faces]]).reshape(-1, 2), axis=1))
    # the faces' own corners or the ones found from their sides: the same segments
    again = zero_set(mesh.vertices, features, sides, g)
    assert np.array_equal(again.points, seg.points) and np.array_equal(again.edges, seg.edges)

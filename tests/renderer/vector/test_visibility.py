"""SVG visibility against a ray-cast oracle (trimesh ray queries, no GL), and silhouettes at
depth discontinuities: neither dropped nor doubled."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import trimesh
from meshgen import cube_obj, uv_sphere_obj
from numpy.typing import NDArray
from oracles import project
from svg_oracles import distance_to_segments, layer_lines, layers, parse, segments

from api_schemas.request import RenderRequest

SIZE = 512
TOL_PX = 0.6  # a sample lies on an SVG line within this distance


def _eye(prov: dict[str, Any]) -> NDArray[np.float64]:
    view = np.array(prov["view"])
    eye: NDArray[np.float64] = np.linalg.inv(view)[:3, 3]
    return eye


def _edge_types(mesh: trimesh.Trimesh, eye: NDArray[np.float64], crease_deg: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Independent of the renderer: (edges (k, 2), faces (k, 2), -1 = none) per line type."""
    adj, adj_edges = mesh.face_adjacency, mesh.face_adjacency_edges
    normals = mesh.face_normals
    front = np.einsum("ij,ij->i", normals, eye - mesh.triangles_center) > 0
    crease = np.degrees(mesh.face_adjacency_angles) > crease_deg
    sil = front[adj[:, 0]] != front[adj[:, 1]]
    counts = trimesh.grouping.group_rows(mesh.edges_sorted, require_count=1)
    boundary = mesh.edges_sorted[counts]
    bfaces = np.stack([mesh.edges_face[counts], np.full(len(counts), -1)], axis=1)
    return {"crease": (adj_edges[crease], adj[crease]), "silhouette": (adj_edges[sil], adj[sil]),
            "boundary": (boundary, bfaces)}


def _occluded(rays: Any, pts: np.ndarray, eye: np.ndarray, own: np.ndarray, eps: float) -> np.ndarray:
    """(n,) bool: a ray from each point toward the eye hits a face other than ``own`` (n, 2)."""
    direction = eye - pts
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    tri, ray, loc = rays.intersects_id(pts, direction, multiple_hits=True, return_locations=True)
    far = np.linalg.norm(loc - pts[ray], axis=1) > eps
    blocking = far & (tri != own[ray, 0]) & (tri != own[ray, 1])
    occluded = np.zeros(len(pts), bool)
    occluded[ray[blocking]] = True
    return occluded


def agreement(scene: Any, name: str | bytes, params: dict[str, Any], *, max_edges: int = 1500,
              slack_px: float = 0.0, nearest: bool = False) -> dict[str, tuple[float, int]]:
    """Per line type: the fraction of edge samples where the SVG agrees with a ray cast
    toward the eye (unoccluded: on the type's layer and not on the hidden layer; occluded:
    the reverse), and the sample count. With ``slack_px`` a disagreeing sample still agrees
    when a ray from a point that far away in the image plane (4 directions, same depth)
    gives the SVG's answer: agreement to within that many pixels.

    ``nearest``: a sample within ``TOL_PX`` of both layers takes the answer of the nearer
    one (its own line, not a neighbour's: on a zig-zag rim, visible and hidden pieces of
    neighbouring edges lie within ``TOL_PX`` of each other, where the plain reading can
    answer neither way)."""
    s = scene(name)
    request = RenderRequest.model_validate(params)
    result = s.renderer.render(s.prepared, request)
    prov, root = result.provenance, parse(result.svg())
    mesh = trimesh.Trimesh(s.prepared.mesh.vertices, s.prepared.mesh.faces, process=False)
    eye = _eye(prov)
    view, proj = np.array(prov["view"]), np.array(prov["projection"])
    g = layers(root)
    hidden = segments(layer_lines(g["hidden"])) if "hidden" in g else np.zeros((0, 2, 2))
    rays = trimesh.ray.ray_triangle.RayMeshIntersector(mesh)
    eps = 1e-6 * float(np.linalg.norm(mesh.extents))
    rng = np.random.default_rng(0)
    out = {}
    for kind, (edges, faces) in _edge_types(mesh, eye, request.lines.crease.angle).items():
        if kind not in g or len(edges) == 0:
            continue
        if len(edges) > max_edges:
            pick = np.sort(rng.choice(len(edges), max_edges, replace=False))
            edges, faces = edges[pick], faces[pick]
        t = np.linspace(0.05, 0.95, 7)
        a, b = mesh.vertices[edges[:, 0]], mesh.vertices[edges[:, 1]]
        pts = (a[:, None] + (b - a)[:, None] * t[None, :, None]).reshape(-1, 3)
        own = np.repeat(faces, len(t), axis=0)
        occluded = _occluded(rays, pts, eye, own, eps)
        px = project(prov, pts, request.output.width, request.output.height)
        on_visible = distance_to_segments(px, segments(layer_lines(g[kind]))) <= TOL_PX
        on_hidden = distance_to_segments(px, hidden) <= TOL_PX
        if nearest:
            d_visible = distance_to_segments(px, segments(layer_lines(g[kind])))
            d_hidden = distance_to_segments(px, hidden)
            on_visible &= ~on_hidden | (d_visible <= d_hidden)
            on_hidden &= d_hidden < d_visible
        agree = np.where(occluded, ~on_visible & on_hidden, on_visible & ~on_hidden)
        if slack_px > 0 and not agree.all():
            bad = np.flatnonzero(~agree)
            svg_says = np.where(on_visible[bad], False, True)  # occluded?
            depth = -(np.c_[pts[bad], np.ones(len(bad))] @ view.T)[:, 2]
            pixel = 2.0 * (depth if proj[3, 2] != 0 else 1.0) / (proj[1, 1] * request.output.height)
            for axis in (view[0, :3], view[1, :3]):
                for sign in (-1.0, 1.0):
                    moved = pts[bad] + sign * slack_px * pixel[:, None] * axis[None, :]
                    agree[bad] |= _occluded(rays, moved, eye, own[bad], eps) == svg_says
        out[kind] = (float(agree.mean()), len(pts))
    return out


def _params(**camera: Any) -> dict[str, Any]:
    return {"output": {"format": "svg", "width": SIZE, "height": SIZE},
            "camera": camera, "lines": {"hidden": {"mode": "dashed"}, "boundary": {"enabled": True}}}


@pytest.mark.parametrize("camera", [
    {"azimuth": 35.0, "elevation": 25.0},
    {"azimuth": -120.0, "elevation": -30.0, "projection": "orthographic"},
])
def test_cube_visibility_agrees_with_ray_casting(scene, camera: dict[str, Any]) -> None:  # type: ignore[no-untyped-def]
    result = agreement(lambda n: scene(n, "obj"), cube_obj(2.0), _params(**camera))
    assert set(result) == {"crease", "silhouette"}
    for kind, (fraction, count) in result.items():
        assert fraction >= 0.99, f"{kind}: {fraction:.2%} of {count} samples agree"


@pytest.mark.parametrize("mesh,slack_px,nearest,target", [
    ("fandisk.obj", 0.5, False, 0.99), ("stanford-bunny.obj", 0.5, False, 0.99),
    # strict: no slack; a sample near both layers read by the nearer (issue 17: >= 90 %)
    ("fandisk.obj", 0.0, True, 0.99), ("stanford-bunny.obj", 0.0, True, 0.90),
])
def test_shared_mesh_visibility_agrees_with_ray_casting(  # type: ignore[no-untyped-def]
    scene, mesh: str, slack_px: float, nearest: bool, target: float,
) -> None:
    result = agreement(scene, mesh, _params(azimuth=30.0, elevation=20.0), max_edges=500,
                       slack_px=slack_px, nearest=nearest)
    total = sum(f * n for f, n in result.values()) / sum(n for _, n in result.values())
    assert total >= target, f"{mesh}: {total:.2%} agree ({result})"
    for kind, (fraction, count) in result.items():
        assert fraction >= target - 0.05, f"{mesh} {kind}: {fraction:.2%} of {count}"


def _sphere_svg(renderer, hidden: str = "dashed") -> tuple[Any, Any, dict[str, Any]]:  # type: ignore[no-untyped-def]
    prepared = renderer.load(uv_sphere_obj(24, 48), "obj")
    request = RenderRequest.model_validate({
        "output": {"format": "svg", "width": SIZE, "height": SIZE},
        "camera": {"azimuth": 23.0, "elevation": 17.0},
        "lines": {"crease": {"enabled": False}, "hidden": {"mode": hidden}},
    })
    result = renderer.render(prepared, request)
    return prepared, parse(result.svg()), result.provenance


def test_sphere_silhouette_is_one_closed_path_neither_dropped_nor_doubled(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared, root, prov = _sphere_svg(renderer)
    paths = list(layers(root)["silhouette"].iter("{http://www.w3.org/2000/svg}path"))
    assert len(paths) == 1 and paths[0].get("d", "").endswith("Z")
    # Oracle: the front/back boundary of the faces, projected; its length is the perimeter.
    mesh = trimesh.Trimesh(prepared.mesh.vertices, prepared.mesh.faces, process=False)
    edges, _ = _edge_types(mesh, _eye(prov), 180.0)["silhouette"]
    px = project(prov, mesh.vertices.astype(np.float64), SIZE, SIZE)
    perimeter = np.linalg.norm(px[edges[:, 0]] - px[edges[:, 1]], axis=1).sum()
    (line,) = layer_lines(layers(root)["silhouette"])
    drawn = np.linalg.norm(np.diff(line, axis=0), axis=1).sum()
    assert drawn == pytest.approx(perimeter, rel=0.01)
    # No part of the rim is hidden: the hidden layer holds only the back of the sphere's
    # outline ... which is none of it: a convex silhouette occludes nothing and nothing it.
    assert len(layer_lines(layers(root)["hidden"])) == 0


def test_hidden_lines_removed_or_all_shown(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load(cube_obj(2.0), "obj")
    base = {"output": {"format": "svg", "width": 256, "height": 256},
            "camera": {"azimuth": 35.0, "elevation": 25.0},
            "lines": {"silhouette": {"enabled": False}}}
    counts = {}
    for mode in ("off", "show", "dashed", "faint"):
        params = {**base, "lines": {**base["lines"], "hidden": {"mode": mode}}}
        root = parse(renderer.render(prepared, RenderRequest.model_validate(params)).svg())
        g = layers(root)
        counts[mode] = (len(segments(layer_lines(g["crease"]))),
                        len(segments(layer_lines(g["hidden"]))) if "hidden" in g else None)
    assert counts["off"] == (9, None) and counts["show"] == (12, None)
    assert counts["dashed"] == counts["faint"] == (9, 3)

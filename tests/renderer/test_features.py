"""renderer.features: edges and faces per edge, dihedrals, normals, against analytic oracles."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from meshgen import (
    CUBE_CORNERS,
    CUBE_QUAD_NORMALS,
    CUBE_QUADS,
    cube_obj,
    obj_bytes,
    open_box_obj,
    uv_sphere_obj,
)

import renderer.features as features_module
from renderer.features import MeshFeatures, compute_features, crease_edges
from renderer.mesh import Mesh, load_mesh


def features_of(data: bytes, fmt: str = "obj") -> tuple[Mesh, MeshFeatures]:
    mesh = load_mesh(data, fmt)
    return mesh, compute_features(mesh)


def axis_aligned(mesh: Mesh, edges: np.ndarray) -> np.ndarray:
    """(k,) bool: the edge's endpoints differ in exactly one coordinate (a box edge)."""
    delta = mesh.vertices[edges[:, 0]] != mesh.vertices[edges[:, 1]]
    one: np.ndarray = delta.sum(axis=1) == 1
    return one


def test_cube_has_18_edges_all_manifold_sorted_and_typed() -> None:
    mesh, feats = features_of(cube_obj())
    assert feats.edges.shape == (18, 2) and feats.edges.dtype == np.int32
    assert (feats.edges[:, 0] < feats.edges[:, 1]).all()
    assert np.array_equal(np.lexsort(feats.edges.T[::-1]), np.arange(18))
    assert (feats.edge_face_count == 2).all() and feats.manifold.all()
    assert feats.boundary_edges.shape == (0, 2) and feats.non_manifold_edges.shape == (0, 2)
    assert axis_aligned(mesh, feats.edges).sum() == 12  # 12 box edges + 6 quad diagonals


def test_edge_faces_are_faces_that_hold_the_edge() -> None:
    mesh, feats = features_of(uv_sphere_obj(8, 12))
    for side in (0, 1):
        face = mesh.faces[feats.edge_faces[:, side]]
        for end in (0, 1):
            assert (face == feats.edges[:, end, None]).any(axis=1).all()
    assert (feats.edge_faces[:, 0] < feats.edge_faces[:, 1]).all()


def test_cube_creases_at_60_degrees_are_the_12_box_edges() -> None:
    mesh, feats = features_of(cube_obj())
    creases = crease_edges(feats, 60.0)
    assert creases.shape == (12, 2) and axis_aligned(mesh, creases).all()
    box = axis_aligned(mesh, feats.edges)
    np.testing.assert_allclose(feats.dihedral_deg[box], 90.0, atol=1e-4)
    np.testing.assert_allclose(feats.dihedral_deg[~box], 0.0, atol=1e-2)
    assert crease_edges(feats, 90.5).shape == (0, 2)


def test_cube_normals_areas_and_hard_corner_normals() -> None:
    mesh, feats = features_of(cube_obj(2.0))
    assert feats.face_areas.dtype == np.float32 and feats.face_areas.sum() == pytest.approx(24.0)
    outward = {tuple(n) for n in CUBE_QUAD_NORMALS.tolist()}
    assert {tuple(n) for n in np.round(feats.face_normals).astype(int).tolist()} == outward
    # 90 degree edges are sharper than SMOOTH_ANGLE_DEG: every corner shades flat
    flat = np.repeat(feats.face_normals[:, None], 3, axis=1)
    np.testing.assert_allclose(feats.corner_normals, flat, atol=1e-6)
    # area weights depend on which diagonal split each quad: only roughly along the corner
    corner = mesh.vertices / np.linalg.norm(mesh.vertices, axis=1, keepdims=True)
    assert (np.einsum("ij,ij->i", feats.vertex_normals, corner) > 0.9).all()


def test_open_box_has_4_boundary_edges_around_its_top() -> None:
    mesh, feats = features_of(open_box_obj(2.0))
    boundary = feats.boundary_edges
    assert boundary.shape == (4, 2)
    assert (mesh.vertices[boundary][..., 2] == 1.0).all()
    assert np.isnan(feats.dihedral_deg[feats.edge_face_count == 1]).all()
    assert (feats.edge_faces[feats.edge_face_count == 1, 1] == -1).all()
    assert feats.manifold.sum() == 8 + 5  # box edges but the top 4, and 5 quad diagonals
    assert crease_edges(feats, 1.0).shape == (8, 2)


def test_three_faces_on_one_edge_are_non_manifold_and_keep_the_first_two() -> None:
    fin = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]], float)
    _, feats = features_of(obj_bytes(fin, [[0, 1, 2], [0, 1, 3], [1, 0, 4]]))
    np.testing.assert_array_equal(feats.non_manifold_edges, [[0, 1]])
    row = np.flatnonzero(feats.edge_face_count == 3)
    np.testing.assert_array_equal(feats.edge_faces[row], [[0, 1]])
    assert np.isnan(feats.dihedral_deg[row]).all()


@pytest.mark.parametrize(("hinge_deg", "smooth"), [(45.0, True), (75.0, False)])
def test_corner_normals_smooth_only_below_the_smooth_angle(hinge_deg: float, smooth: bool) -> None:
    a = np.radians(hinge_deg)  # two triangles folded by hinge_deg about the x axis
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -np.cos(a), np.sin(a)]], float)
    _, feats = features_of(obj_bytes(pts, [[0, 1, 2], [1, 0, 3]]))
    assert feats.dihedral_deg[feats.manifold] == pytest.approx(hinge_deg, abs=1e-3)
    shared = feats.corner_normals[0, :2]  # face 0, corners at vertices 0 and 1 (on the hinge)
    if smooth:
        mean = feats.face_normals.sum(axis=0) / np.linalg.norm(feats.face_normals.sum(axis=0))
        np.testing.assert_allclose(shared, [mean, mean], atol=1e-6)
    else:
        np.testing.assert_allclose(shared, [feats.face_normals[0]] * 2, atol=1e-6)


def test_sphere_normals_are_radial_and_smooth() -> None:
    mesh, feats = features_of(uv_sphere_obj(32, 64, radius=3.0))
    radial = mesh.vertices / 3.0
    np.testing.assert_allclose(feats.vertex_normals, radial, atol=0.02)
    np.testing.assert_allclose(feats.corner_normals, radial[mesh.faces], atol=0.02)
    np.testing.assert_allclose(np.linalg.norm(feats.vertex_normals, axis=1), 1.0, atol=1e-6)


def test_inconsistent_winding_is_measured_as_given() -> None:
    triangles = CUBE_QUADS[:, [0, 1, 2, 0, 2, 3]].reshape(-1, 3)
    triangles[0] = triangles[0, ::-1]  # one triangle of the -x quad turned inside out
    _, feats = features_of(obj_bytes(CUBE_CORNERS, triangles.tolist()))
    assert (np.abs(feats.dihedral_deg - 180.0) < 1e-3).sum() == 1  # that quad's diagonal
    assert (np.abs(feats.dihedral_deg - 90.0) < 1e-3).sum() == 12
    assert (feats.dihedral_deg < 1e-3).sum() == 5


def test_huge_valence_vertex_falls_back_to_flat_corners() -> None:
    n = features_module.MAX_SMOOTH_VALENCE + 1  # a cone whose apex has n faces
    phi = np.linspace(0, 2 * np.pi, n, endpoint=False)
    pts = np.vstack([[0, 0, 1], np.c_[np.cos(phi), np.sin(phi), np.zeros(n)]])
    fan = [[0, 1 + i, 1 + (i + 1) % n] for i in range(n)]
    mesh, feats = features_of(obj_bytes(pts, fan))
    apex = mesh.faces == 0
    np.testing.assert_allclose(feats.corner_normals[apex], feats.face_normals, atol=1e-6)


def test_blocked_smoothing_matches_one_block(monkeypatch: pytest.MonkeyPatch) -> None:
    mesh = load_mesh(uv_sphere_obj(12, 24), "obj")
    whole = compute_features(mesh).corner_normals
    monkeypatch.setattr(features_module, "_PAIR_BLOCK", 50)
    np.testing.assert_array_equal(compute_features(mesh).corner_normals, whole)


def test_features_are_read_only() -> None:
    _, feats = features_of(cube_obj())
    for name in MeshFeatures.FIELDS:
        assert not getattr(feats, name).flags.writeable, name
    with pytest.raises(AttributeError, match="frozen"):
        feats.edges = feats.edges  # type: ignore[misc]


def test_vertex_normals_made_on_first_use_are_the_area_weighted_sums(meshes_dir: Path) -> None:
    mesh, feats = features_of((meshes_dir / "stanford-bunny.obj").read_bytes())
    assert callable(feats._vertex_normals)  # not made by compute_features
    # oracle: float64 sum of (b - a) x (c - a) over each vertex's faces, normalised
    v = mesh.vertices.astype(np.float64)[mesh.faces]
    cross = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    sums = np.zeros((len(mesh.vertices), 3))
    for k in range(3):
        np.add.at(sums, mesh.faces[:, k], cross)
    want = sums / np.linalg.norm(sums, axis=1, keepdims=True)
    got = feats.vertex_normals
    assert got.dtype == np.float32 and got.shape == (len(mesh.vertices), 3) and not got.flags.writeable
    assert np.abs(got - want).max() < 1e-5
    assert feats.vertex_normals is got  # made once


def test_spot_is_closed_after_merging(meshes_dir: Path) -> None:
    _, feats = features_of((meshes_dir / "spot.obj").read_bytes())
    assert len(feats.boundary_edges) == 0 and len(feats.non_manifold_edges) == 0


def test_bunny_has_holes_at_its_bottom(meshes_dir: Path) -> None:
    mesh, feats = features_of((meshes_dir / "stanford-bunny.obj").read_bytes())
    assert len(feats.boundary_edges) > 0
    (_, y_min, _), (_, y_max, _) = mesh.bounds
    y = mesh.vertices[feats.boundary_edges.ravel(), 1]
    assert (y < y_min + 0.2 * (y_max - y_min)).all()


def test_fandisk_crease_count_never_grows_with_the_angle(meshes_dir: Path) -> None:
    _, feats = features_of((meshes_dir / "fandisk.obj").read_bytes())
    counts = [len(crease_edges(feats, angle)) for angle in range(0, 181, 5)]
    assert counts == sorted(counts, reverse=True) and counts[0] > counts[-1] == 0
    assert counts[0] <= int(feats.manifold.sum())


def random_soup(n_vertices: int, n_faces: int, seed: int) -> Mesh:
    """Faces over few vertices: non-manifold edges, busy vertices, both windings."""
    rng = np.random.default_rng(seed)
    vertices = rng.normal(size=(n_vertices, 3)).astype(np.float32)
    faces = np.array([rng.choice(n_vertices, 3, replace=False) for _ in range(n_faces)], dtype=np.int32)
    return Mesh(vertices=vertices, faces=faces, content_hash="soup", source_format="obj")


@pytest.mark.parametrize("n_vertices", [5, 40, 400])
def test_edge_faces_are_the_two_lowest_faces_on_each_edge(n_vertices: int) -> None:
    mesh = random_soup(n_vertices, 600, seed=n_vertices)
    feats = compute_features(mesh)
    on_edge: dict[tuple[int, int], list[int]] = {}
    for face, tri in enumerate(mesh.faces.tolist()):  # brute force, in face order
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            on_edge.setdefault((min(a, b), max(a, b)), []).append(face)
    assert [tuple(e) for e in feats.edges.tolist()] == sorted(on_edge)
    expected = [(faces + [-1])[:2] for _, faces in sorted(on_edge.items())]
    assert feats.edge_faces.tolist() == expected
    assert feats.edge_face_count.tolist() == [len(f) for _, f in sorted(on_edge.items())]


@pytest.mark.parametrize("n_vertices", [5, 40, 400])
def test_corner_normals_follow_their_definition(n_vertices: int) -> None:
    mesh = random_soup(n_vertices, 600, seed=n_vertices)
    feats = compute_features(mesh)
    cross = np.cross(*(mesh.vertices[mesh.faces[:, k]] - mesh.vertices[mesh.faces[:, 0]] for k in (1, 2)))
    unit = cross / np.linalg.norm(cross, axis=1, keepdims=True)
    limit = np.cos(np.radians(features_module.SMOOTH_ANGLE_DEG))
    for face, tri in enumerate(mesh.faces):
        for k, v in enumerate(tri):
            around = np.flatnonzero((mesh.faces == v).any(axis=1))
            chosen = around[unit[around] @ unit[face] >= limit]
            total = cross[chosen].sum(axis=0)
            np.testing.assert_allclose(feats.corner_normals[face, k], total / np.linalg.norm(total), atol=1e-5)


def test_per_vertex_smoothing_gives_the_pair_paths_bits(monkeypatch: pytest.MonkeyPatch) -> None:
    mesh = load_mesh(uv_sphere_obj(12, 24), "obj")  # smooth: every vertex takes the fast path
    fast = compute_features(mesh).corner_normals
    monkeypatch.setattr(features_module, "_EASY_COS", 2.0)  # no vertex is easy: pairs only
    assert compute_features(mesh).corner_normals.tobytes() == fast.tobytes()


@pytest.mark.parametrize("name", ["fandisk.obj", "stanford-bunny.obj"])
def test_features_in_tiny_blocks_have_the_bits_of_one_block(
        monkeypatch: pytest.MonkeyPatch, meshes_dir: Path, name: str) -> None:
    import renderer.prepared as prepared_module
    import renderer.triangles as triangles_module

    data = (meshes_dir / name).read_bytes()
    whole_mesh = load_mesh(data, name)
    whole = compute_features(whole_mesh)
    centroids = prepared_module.face_centroids(whole_mesh)
    for module in (triangles_module, features_module, prepared_module):
        monkeypatch.setattr(module, "BLOCK", 7)  # blocks of 7 faces (21 corners per vertex block)
    mesh = load_mesh(data, name)
    assert mesh.vertices.tobytes() == whole_mesh.vertices.tobytes()
    assert mesh.faces.tobytes() == whole_mesh.faces.tobytes()
    blocked = compute_features(mesh)
    for field in MeshFeatures.FIELDS:
        assert getattr(blocked, field).tobytes() == getattr(whole, field).tobytes(), field
    assert prepared_module.face_centroids(mesh).tobytes() == centroids.tobytes()

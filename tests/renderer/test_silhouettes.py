"""renderer.silhouettes: the per-frame object-space tests against a float64 per-face oracle."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from api_schemas.camera import Camera
from renderer.camera import make_view
from renderer.mesh import load_mesh
from renderer.prepared import PreparedMesh
from renderer.silhouettes import FacingTest, front_facing, silhouette_edges


@pytest.fixture(scope="module")
def bunny(meshes_dir: Path) -> PreparedMesh:
    return PreparedMesh.build(load_mesh((meshes_dir / "stanford-bunny.obj").read_bytes(), "obj"))


def facing_oracle(prepared: PreparedMesh, eye: np.ndarray, forward: np.ndarray, ortho: bool) -> np.ndarray:
    """(f,) bool: n . (eye - centroid) > 0 (n . -forward under orthographic), all float64,
    centroids as the mean of the float64 corners."""
    mesh = prepared.mesh
    corners = mesh.vertices.astype(np.float64)[mesh.faces]
    n = prepared.features.face_normals.astype(np.float64)
    toward = np.broadcast_to(-forward, n.shape) if ortho else eye - corners.mean(axis=1)
    facing: np.ndarray = np.einsum("ij,ij->i", n, toward) > 0
    return facing


CAMERAS = [Camera(azimuth=az, elevation=el, projection=proj)
           for az in (0.0, 37.0, 200.0) for el in (0.0, 25.0) for proj in ("perspective", "orthographic")]


@pytest.mark.parametrize("camera", CAMERAS, ids=lambda c: f"{c.azimuth:g}-{c.elevation:g}-{c.projection}")
def test_front_facing_agrees_with_a_float64_oracle_off_the_edge_on_faces(
        bunny: PreparedMesh, camera: Camera) -> None:
    view = make_view(camera, bunny.center, bunny.radius, 512, 512)
    got = front_facing(bunny.features, bunny.centroids, view, bunny.facing)
    want = facing_oracle(bunny, view.eye, view.forward, view.orthographic)
    # the oracle's centroids round differently: only faces seen almost edge-on may differ
    mesh = bunny.mesh
    n = bunny.features.face_normals.astype(np.float64)
    toward = (np.broadcast_to(-view.forward, n.shape) if view.orthographic
              else view.eye - mesh.vertices.astype(np.float64)[mesh.faces].mean(axis=1))
    cos = np.einsum("ij,ij->i", n, toward) / np.linalg.norm(toward, axis=1)
    clear = np.abs(cos) > 1e-6
    assert got.dtype == np.bool_ and got.shape == want.shape
    assert np.array_equal(got[clear], want[clear])
    assert 0.3 < got.mean() < 0.7  # a closed mesh shows about half its faces


@pytest.mark.parametrize("camera", CAMERAS[:4], ids=lambda c: f"{c.azimuth:g}-{c.elevation:g}-{c.projection}")
def test_silhouette_edges_are_the_manifold_edges_between_facing_and_not(
        bunny: PreparedMesh, camera: Camera) -> None:
    view = make_view(camera, bunny.center, bunny.radius, 512, 512)
    facing = front_facing(bunny.features, bunny.centroids, view)
    edges, faces = bunny.manifold
    want = edges[facing[faces[:, 0]] != facing[faces[:, 1]]]
    for got in (silhouette_edges(bunny.features, bunny.centroids, view, test=bunny.facing),
                silhouette_edges(bunny.features, bunny.centroids, view, bunny.manifold),
                silhouette_edges(bunny.features, bunny.centroids, view)):
        assert got.dtype == np.int32 and got.shape == want.shape and len(got) > 100
        assert np.array_equal(got, want)


def test_facing_test_holds_the_planes_of_the_faces(bunny: PreparedMesh) -> None:
    test = FacingTest.of(bunny.features, bunny.centroids, bunny.manifold)
    n = bunny.features.face_normals
    assert np.array_equal(test.normals, n.T) and test.normals.flags.c_contiguous
    offsets = (n.astype(np.float64) * bunny.centroids).sum(axis=1)
    assert np.allclose(test.offsets, offsets, atol=1e-6 * bunny.radius)
    assert np.array_equal(test.edges.view(np.int32).reshape(-1, 2), bunny.manifold[0])
    assert np.array_equal(np.stack([test.face0, test.face1], axis=1), bunny.manifold[1])

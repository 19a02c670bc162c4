"""renderer.gl.buffers: the indexed surface gives every corner the attributes of the soup."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from renderer.features import compute_features
from renderer.gl.buffers import _indexed_soup
from renderer.mesh import load_mesh


@pytest.mark.parametrize("name", ["fandisk.obj", "stanford-bunny.obj", "spot.obj"])
def test_indexed_surface_reproduces_the_corner_soup_bit_for_bit(meshes_dir: Path, name: str) -> None:
    mesh = load_mesh((meshes_dir / name).read_bytes(), name)
    corner = compute_features(mesh).corner_normals
    surface, index = _indexed_soup(mesh.vertices, mesh.faces, corner)
    assert surface.dtype == np.float32 and index.dtype == np.int32 and index.shape == (3 * len(mesh.faces),)
    soup = np.concatenate([mesh.vertices[mesh.faces].reshape(-1, 3), corner.reshape(-1, 3)], axis=1)
    assert np.array_equal(surface[index].view(np.int32), soup.view(np.int32))  # the same bits
    # shared: at most one record per vertex plus one per corner across a crease
    split = (corner.reshape(-1, 3) != surface[mesh.faces.ravel(), 3:]).any(axis=1)
    assert len(surface) == len(mesh.vertices) + int(split.sum())
    assert len(surface) < 3 * len(mesh.faces) / 2


def test_indexed_surface_splits_the_corners_of_a_hard_cube_edge() -> None:
    from meshgen import cube_obj

    mesh = load_mesh(cube_obj(), "obj")
    corner = compute_features(mesh).corner_normals  # 90 deg creases: every face its own normal
    surface, index = _indexed_soup(mesh.vertices, mesh.faces, corner)
    # at least one record per (corner, side): 24; a soup has 36 (two triangles per side)
    assert 24 <= len(surface) < 36
    assert len({(tuple(p), tuple(n)) for p, n in zip(surface[:, :3], surface[:, 3:], strict=True)}) >= 24
    assert np.array_equal(surface[index, 3:], corner.reshape(-1, 3))


def test_indexed_surface_in_tiny_blocks_is_the_same(meshes_dir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import renderer.gl.buffers as buffers_module

    mesh = load_mesh((meshes_dir / "fandisk.obj").read_bytes(), "obj")
    corner = compute_features(mesh).corner_normals
    surface, index = _indexed_soup(mesh.vertices, mesh.faces, corner)
    monkeypatch.setattr(buffers_module, "_CORNER_BLOCK", 5)
    small_surface, small_index = _indexed_soup(mesh.vertices, mesh.faces, corner)
    assert small_surface.tobytes() == surface.tobytes() and small_index.tobytes() == index.tobytes()

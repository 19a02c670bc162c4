"""renderer.mesh: formats, merging by position, and a clear error for each kind of bad input."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
import trimesh
from meshgen import (
    cube_obj,
    cube_triangles,
    export_bytes,
    obj_bytes,
    stl_binary_bytes,
    two_cubes_glb,
    uv_sphere_obj,
    zip_bytes,
)

from renderer.errors import LimitExceeded, MeshError, UnsupportedFormat
from renderer.mesh import _check_archive, content_hash, detect_format, load_mesh, merge_rows, supported_formats

TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
PLY_HEADER = (
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n"
)


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("bunny.OBJ", "obj"),
        ("stl", "stl"),
        ("dir.v2/part.Glb", "glb"),
        ("C:\\m\\x.ply", "ply"),
        (".off", "off"),
    ],
)
def test_detect_format_normalises_names_and_extensions(name: str, expected: str) -> None:
    assert detect_format(name) == expected


def test_unknown_extension_lists_the_supported_formats() -> None:
    with pytest.raises(UnsupportedFormat, match=r"format 'xyz'.*supported formats: .*obj"):
        detect_format("cloud.xyz")


def test_3mf_is_read_or_refused_naming_the_missing_package() -> None:
    if "3mf" in supported_formats():
        assert load_mesh(export_bytes(trimesh.creation.box(), "3mf"), "3mf").faces.shape == (12, 3)
    else:
        with pytest.raises(UnsupportedFormat, match="lxml"):
            load_mesh(b"PK", "part.3mf")


def test_cube_obj_merges_normal_seams_and_triangulates_quads() -> None:
    mesh = load_mesh(cube_obj(2.0), "cube.obj")
    assert mesh.vertices.shape == (8, 3) and mesh.vertices.dtype == np.float32
    assert mesh.faces.shape == (12, 3) and mesh.faces.dtype == np.int32
    assert mesh.source_format == "obj"
    np.testing.assert_array_equal(mesh.bounds, [[-1, -1, -1], [1, 1, 1]])
    center, radius = mesh.bounding_sphere()
    np.testing.assert_array_equal(center, [0, 0, 0])
    assert radius == pytest.approx(np.sqrt(3))
    assert not mesh.vertices.flags.writeable and not mesh.faces.flags.writeable


def test_content_hash_is_sha256_of_format_and_bytes() -> None:
    data = cube_obj()
    assert load_mesh(data, "a.obj").content_hash == hashlib.sha256(b"obj\0" + data).hexdigest()
    assert load_mesh(cube_obj(3.0), "obj").content_hash != load_mesh(data, "obj").content_hash


def test_spot_merges_uv_seams(meshes_dir: Path) -> None:
    data = (meshes_dir / "spot.obj").read_bytes()
    raw = trimesh.load_scene(meshes_dir / "spot.obj", process=False).to_mesh()
    mesh = load_mesh(data, "spot.obj")
    assert len(mesh.vertices) < len(raw.vertices)
    assert len(mesh.faces) == len(raw.faces)


@pytest.mark.parametrize("file_type", ["obj", "stl", "stl_ascii", "ply", "off", "glb", "gltf"])
def test_every_format_round_trips_the_cube(file_type: str) -> None:
    data = export_bytes(trimesh.creation.box(extents=(2, 2, 2)), file_type)
    mesh = load_mesh(data, file_type.removesuffix("_ascii"))
    assert mesh.faces.shape == (12, 3)
    assert mesh.vertices.shape == (8, 3)
    np.testing.assert_allclose(mesh.bounds, [[-1, -1, -1], [1, 1, 1]])


def test_hand_written_binary_stl_merges_to_eight_corners() -> None:
    mesh = load_mesh(stl_binary_bytes(cube_triangles(2.0)), "cube.stl")
    assert mesh.vertices.shape == (8, 3) and mesh.faces.shape == (12, 3)


def test_glb_scene_is_flattened_with_its_transforms() -> None:
    mesh = load_mesh(two_cubes_glb(offset=5.0), "pair.glb")
    assert mesh.faces.shape == (24, 3) and mesh.vertices.shape == (16, 3)
    np.testing.assert_allclose(mesh.bounds, [[-6, -1, -1], [6, 1, 1]])
    assert sorted(set(mesh.vertices[:, 0].tolist())) == [-6, -4, 4, 6]


def test_degenerate_faces_and_unused_vertices_are_dropped() -> None:
    data = (TRIANGLE + "v 2 0 0\nv 9 9 9\nf 1 2 3\nf 1 2 4\nf 1 1 3\n").encode()
    mesh = load_mesh(data, "obj")  # face 2 is collinear, face 3 repeats a vertex, v5 unused
    assert mesh.faces.shape == (1, 3) and mesh.vertices.shape == (3, 3)
    np.testing.assert_array_equal(mesh.bounds, [[0, 0, 0], [1, 1, 0]])


def test_latin1_obj_loads_without_an_encoding_guess() -> None:
    assert load_mesh(b"# caf\xe9\n" + cube_obj(), "obj").faces.shape == (12, 3)


NAN_OBJ = b"v 0 0 nan\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"
COLLINEAR_OBJ = (TRIANGLE + "v 2 0 0\nf 1 2 4\nf 2 4 1\n").encode()
EXTERNAL_GLTF = b'{"buffers": [{"uri": "mesh.bin", "byteLength": 4}]}'
BAD_OFF = b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99\n"
BAD_INPUTS = {
    "empty": (b"", "obj", r"mesh file is empty \(0 bytes\)"),
    "binary-as-obj": (b"\x00\xff\x13junk" * 20, "obj", "as OBJ: it holds binary data"),
    "text-not-obj": (b"hello\nnot a mesh\n", "obj", "as OBJ: no geometry found"),
    "garbage-ply": (b"garbage", "ply", "could not parse the file as PLY"),
    "garbage-off": (b"garbage", "off", "could not parse the file as OFF"),
    "garbage-glb": (b"garbage-not-a-glb", "glb", "could not parse the file as GLB"),
    "garbage-gltf": (b"garbage", "gltf", "could not parse the file as glTF: not valid JSON"),
    "external-gltf": (EXTERNAL_GLTF, "gltf", "external buffer 'mesh.bin'"),
    "nan": (NAN_OBJ, "obj", "mesh has 2 vertices with NaN or infinite coordinates"),
    "no-faces": (TRIANGLE.encode(), "obj", r"mesh has no faces \(is it a point cloud\?\)"),
    "all-degenerate": (COLLINEAR_OBJ, "obj", "all 2 faces have zero area"),
    "obj-index": ((TRIANGLE + "f 1 2 99\n").encode(), "obj", "as OBJ: an index is out of range"),
    "off-index": (BAD_OFF, "off", "as OFF: OFF file has a face index outside the range"),
    "ply-index": ((PLY_HEADER + "3 0 1 99\n").encode(), "ply", "face index 99 out of range"),
    "ply-negative": ((PLY_HEADER + "3 0 -4 1\n").encode(), "ply", "face index -4 out of range"),
}


@pytest.mark.parametrize(("data", "fmt", "message"), BAD_INPUTS.values(), ids=BAD_INPUTS.keys())
def test_bad_input_raises_mesh_error_saying_what_is_wrong(
    data: bytes, fmt: str, message: str
) -> None:
    with pytest.raises(MeshError, match=message) as caught:
        load_mesh(data, fmt)
    assert type(caught.value) is MeshError


def test_out_of_range_message_counts_the_vertices() -> None:
    with pytest.raises(MeshError, match="^face index 99 out of range for 3 vertices$"):
        load_mesh((PLY_HEADER + "3 0 1 99\n").encode(), "ply")


def test_any_reader_failure_becomes_a_mesh_error(monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(*args: object, **kwargs: object) -> None:
        raise RuntimeError("reader exploded")

    monkeypatch.setattr(trimesh, "load_scene", broken)
    with pytest.raises(MeshError, match="could not parse the file as STL: reader exploded"):
        load_mesh(b"solid x\nendsolid x\n", "stl")


def test_face_limit_names_the_count_and_the_limit() -> None:
    data = uv_sphere_obj(24, 48)  # 2,208 triangles
    with pytest.raises(LimitExceeded, match=r"^mesh has 2,208 faces; the limit is 1,000$"):
        load_mesh(data, "obj", max_faces=1000)
    assert load_mesh(data, "obj", max_faces=2208).faces.shape == (2208, 3)


def test_byte_limit_names_the_size_and_the_limit() -> None:
    data = cube_obj()
    message = rf"^mesh file is {len(data):,} bytes; the limit is 100 bytes$"
    with pytest.raises(LimitExceeded, match=message):
        load_mesh(data, "obj", max_bytes=100)


def test_archive_expanding_past_the_limit_is_refused() -> None:
    bomb = zip_bytes({"3D/3dmodel.model": b"\0" * 1_000_000})
    assert len(bomb) < 10_000
    with pytest.raises(LimitExceeded, match="expands to 1,000,000 bytes; the limit is 10,000"):
        _check_archive(bomb, 10_000)
    with pytest.raises(MeshError, match="not a valid zip archive"):
        _check_archive(b"not a zip", 10_000)


def test_obj_text_with_a_polygon_of_any_size_is_fanned() -> None:
    hexagon = np.c_[np.cos(np.arange(6) * np.pi / 3), np.sin(np.arange(6) * np.pi / 3), np.zeros(6)]
    assert load_mesh(obj_bytes(hexagon, [list(range(6))]), "obj").faces.shape == (4, 3)


def test_merge_rows_gives_trimeshs_unique_rows_in_first_occurrence_order() -> None:
    rows = np.random.default_rng(3).integers(-2, 3, size=(5000, 3)).astype(np.int32)
    unique, inverse = merge_rows(rows)
    expected_unique, expected_inverse = trimesh.grouping.unique_rows(rows, keep_order=True)
    assert np.array_equal(unique, expected_unique) and np.array_equal(inverse, expected_inverse)
    assert merge_rows(rows[:0])[0].shape == (0,)


def test_merge_rows_of_distinct_rows_is_the_identity() -> None:
    rng = np.random.default_rng(5)
    rows = rng.permutation(np.arange(30000, dtype=np.int32).reshape(-1, 3))  # rows all differ
    unique, inverse = merge_rows(rows)
    assert unique.dtype == np.int64 and np.array_equal(unique, np.arange(10000))
    assert np.array_equal(inverse, np.arange(10000))


def test_merge_rows_keeps_rows_apart_whose_hashes_collide() -> None:
    # merge_rows hashes (x << 32 | y) ^ (z * K): these two rows differ and hash alike
    k = -7046029254386353131 & (2**64 - 1)
    x, y = 12345, 67890
    other = ((x << 32) | y) ^ k
    a = (x, y, 0)
    b = (_int32(other >> 32), _int32(other & 0xFFFFFFFF), 1)
    unique, inverse = merge_rows(np.array([a, b, a, b, a], dtype=np.int32))
    assert unique.tolist() == [0, 1] and inverse.tolist() == [0, 1, 0, 1, 0]


def _int32(u: int) -> int:
    """An unsigned 32-bit value as the int32 of the same bits."""
    return u - 2**32 if u >= 2**31 else u


def test_a_digest_the_caller_has_is_not_computed_again(monkeypatch: pytest.MonkeyPatch) -> None:
    data = export_bytes(trimesh.creation.box(), "ply")
    expected = content_hash(data, "ply")
    calls: list[str] = []
    monkeypatch.setattr("renderer.mesh.content_hash", lambda *a, **k: calls.append("hash") or "unused")
    mesh = load_mesh(data, "box.ply", digest=expected)
    assert mesh.content_hash == expected and calls == []

"""renderer.assets.obj through load_mesh: an OBJ + MTL + PNG zip, its materials, UVs and parts,
and references that are missing or point outside the upload."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh
from assetgen import MTL_TEXT, OBJ_TEXT, OBJ_UV, checker, obj_zip, png, zip_files

from renderer.assets import AlphaMode
from renderer.mesh import Mesh, load_mesh


def by_name(mesh: Mesh) -> dict[str, int]:
    return {m.name: i for i, m in enumerate(mesh.materials)}


def test_kd_and_map_kd_are_read_exactly() -> None:
    mesh = load_mesh(obj_zip(), "table.zip")
    assert mesh.source_format == "obj" and mesh.warnings == ()
    wood = mesh.materials[by_name(mesh)["wood"]]
    paint = mesh.materials[by_name(mesh)["paint"]]
    assert wood.base_color == (0.5, 0.25, 1.0, 1.0) and wood.alpha_mode is AlphaMode.OPAQUE
    assert paint.base_color == (0.2, 0.4, 0.6, 0.5) and paint.alpha_mode is AlphaMode.BLEND  # d 0.5
    assert paint.texture is None and wood.texture is not None
    assert wood.texture.name == "textures/checker.png"
    np.testing.assert_array_equal(wood.texture.pixels, checker(8))


def test_objects_and_groups_are_parts_with_their_faces() -> None:
    mesh = load_mesh(obj_zip(), "table.zip")
    counts = dict(zip(mesh.parts, np.bincount(mesh.face_part), strict=True))
    assert counts == {"table_top": 2, "table_legs": 2, "chair_seat": 2}
    top = mesh.parts.index("table_top")
    wood = by_name(mesh)["wood"]
    np.testing.assert_array_equal(mesh.face_material == wood, mesh.face_part == top)


def test_corner_uvs_follow_the_written_vt_flipped_to_v_down() -> None:
    mesh = load_mesh(obj_zip(), "table.zip")
    top = mesh.face_material == by_name(mesh)["wood"]
    assert mesh.corner_uv is not None
    # the top quad's corners (x, y, 1) carry vt (x, y) as written: v up, so corner_uv = (x, 1 - y)
    corners = mesh.vertices[mesh.faces[top]]
    np.testing.assert_array_equal(corners[..., 2], 1.0)
    written = {(0, 0): OBJ_UV[0], (1, 0): OBJ_UV[1], (1, 1): OBJ_UV[2], (0, 1): OBJ_UV[3]}
    want = np.array([written[(int(x), int(y))] for x, y in corners[..., :2].reshape(-1, 2)]).reshape(-1, 3, 2)
    np.testing.assert_allclose(mesh.corner_uv[top], np.stack([want[..., 0], 1 - want[..., 1]], axis=-1))


def test_obj_zip_in_a_folder_resolves_relative_to_the_model() -> None:
    mesh = load_mesh(obj_zip(folder="export/table/"), "table.zip")
    assert mesh.warnings == () and mesh.materials[by_name(mesh)["wood"]].texture is not None


def test_missing_texture_warns_and_keeps_the_flat_kd() -> None:
    mesh = load_mesh(obj_zip(texture=False), "table.zip")
    wood = mesh.materials[by_name(mesh)["wood"]]
    assert wood.texture is None and wood.base_color == (0.5, 0.25, 1.0, 1.0)
    assert mesh.warnings == (
        "texture 'textures/checker.png' is not in the archive; its material keeps its flat color "
        "(add it to the archive with a path relative to the model)",
    )


def test_a_single_obj_upload_warns_that_its_library_needs_a_zip() -> None:
    mesh = load_mesh(OBJ_TEXT.encode(), "table.obj")
    assert mesh.materials == () and (mesh.face_material == -1).all()
    assert mesh.warnings == (
        "material library 'model.mtl' is not in the upload; the model is read without its "
        "materials (upload a .zip holding the model and the files it references)",
    )
    assert sorted(mesh.parts) == ["chair_seat", "table_legs", "table_top"]


@pytest.mark.parametrize(
    "reference", ["../../secret.png", "/etc/secret.png", "C:\\Users\\me\\secret.png", "file:///secret.png"]
)
def test_references_outside_the_archive_never_touch_the_file_system(
    reference: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "secret.png").write_bytes(png(checker(8)))
    monkeypatch.chdir(tmp_path / ".")

    def no_disk(*args: object, **kwargs: object) -> None:
        raise AssertionError("the file system was read")

    monkeypatch.setattr(trimesh.resolvers.FilePathResolver, "get", no_disk)
    mtl = MTL_TEXT.replace("textures/checker.png", reference)
    data = zip_files({"model/model.obj": OBJ_TEXT.encode(), "model/model.mtl": mtl.encode(), "secret.png": b"x"})
    mesh = load_mesh(data, "table.zip")
    assert mesh.materials[by_name(mesh)["wood"]].texture is None
    assert mesh.warnings == (
        f"texture {reference!r} points outside the archive; its material keeps its flat color "
        "(add it to the archive with a path relative to the model)",
    )


def test_a_texture_that_does_not_decode_warns() -> None:
    data = zip_files({"model.obj": OBJ_TEXT.encode(), "model.mtl": MTL_TEXT.encode(), "textures/checker.png": b"junk"})
    mesh = load_mesh(data, "table.zip")
    assert mesh.materials[by_name(mesh)["wood"]].texture is None
    assert mesh.warnings == (
        "texture 'textures/checker.png' could not be decoded (not an image Pillow reads); its "
        "material keeps its flat color",
    )


def test_a_reference_climbing_to_a_file_still_inside_the_archive_is_read() -> None:
    mtl = MTL_TEXT.replace("textures/checker.png", "../textures/checker.png")
    data = zip_files(
        {"model/model.obj": OBJ_TEXT.encode(), "model/model.mtl": mtl.encode(), "textures/checker.png": png(checker(8))}
    )
    mesh = load_mesh(data, "table.zip")
    assert mesh.warnings == () and mesh.materials[by_name(mesh)["wood"]].texture is not None


def test_faces_outside_any_object_are_the_default_part() -> None:
    text = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 2 4 3\n"
    mtl = "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n"
    mesh = load_mesh(zip_files({"m.obj": text.encode(), "m.mtl": mtl.encode()}), "m.zip")
    assert mesh.parts == ("mesh",) and sorted(m.name for m in mesh.materials) == ["a", "b"]


TRIANGLE_OBJ = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl g\nf 1 2 3\n"


def test_tr_is_transparency() -> None:
    mtl = "newmtl g\nKd 0.25 0.5 1\nTr 0.75\n"
    (glass,) = load_mesh(zip_files({"m.obj": TRIANGLE_OBJ.encode(), "m.mtl": mtl.encode()}), "m.zip").materials
    assert glass.base_color == (0.25, 0.5, 1.0, 0.25) and glass.alpha_mode is AlphaMode.BLEND


def test_a_library_trimesh_cannot_read_warns() -> None:
    mtl = "newmtl g\nKd 0.25\n"  # one-value Kd: trimesh's reader gives up on the whole library
    mesh = load_mesh(zip_files({"m.obj": TRIANGLE_OBJ.encode(), "m.mtl": mtl.encode()}), "m.zip")
    assert mesh.materials == ()
    assert mesh.warnings == (
        "no face got a material of the library 'm.mtl' (trimesh could not read it, or no usemtl "
        "names one of its materials); the model is read without its materials",
    )

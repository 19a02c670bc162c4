"""renderer.assets.gltf through load_mesh: materials exactly as written, textures with their
sampler and transform, COLOR_0, alpha modes, unlit, and nodes as parts."""

from __future__ import annotations

import base64
import io
import json
import math
import zipfile
from typing import Any

import numpy as np
import PIL.ImageFile
import pytest
import trimesh
from assetgen import (
    QUAD_FACES,
    QUAD_UV,
    RED_FACTOR,
    checker,
    edit_glb,
    export,
    gltf_zip,
    masked_glb,
    material_named,
    obj_zip,
    texture_info,
    two_material_glb,
    use_extension,
    zip_files,
)

from renderer.assets import AlphaMode, Filter, Material, Wrap
from renderer.assets.gltf import uv_transform
from renderer.errors import MeshError
from renderer.mesh import Mesh, load_mesh


def material(mesh: Mesh, name: str) -> tuple[int, Material]:
    """Index and Material called ``name``."""
    index = next(i for i, m in enumerate(mesh.materials) if m.name == name)
    return index, mesh.materials[index]


def test_two_materials_keep_their_factor_and_texture() -> None:
    mesh = load_mesh(two_material_glb(), "pair.glb")
    assert [m.name for m in mesh.materials] == ["checker", "red"]
    _, board = material(mesh, "checker")
    _, red = material(mesh, "red")
    assert red.base_color == pytest.approx(RED_FACTOR, abs=0) and red.texture is None
    assert board.base_color == (1.0, 1.0, 1.0, 1.0) and board.texture is not None
    np.testing.assert_array_equal(board.texture.pixels, checker(8))
    assert board.texture.size == (8, 8)
    assert all(m.alpha_mode is AlphaMode.OPAQUE and not m.unlit for m in mesh.materials)


def test_faces_know_their_material_and_part() -> None:
    mesh = load_mesh(two_material_glb(), "pair.glb")
    assert mesh.parts == ("checker_quad", "red_box")
    board, _ = material(mesh, "checker")
    on_board = mesh.face_material == board
    assert on_board.sum() == 2 and (~on_board).sum() == 12
    np.testing.assert_array_equal(mesh.face_part[on_board], 0)
    np.testing.assert_array_equal(mesh.face_part[~on_board], 1)
    assert mesh.face_material.dtype == np.int32 and mesh.face_part.dtype == np.int32
    # the child node keeps its parent's transform: the box sits at x = 3
    np.testing.assert_allclose(mesh.bounds, [[0, -1, -1], [4, 1, 1]])


def test_corner_uvs_are_what_was_written_in_gltf_convention() -> None:
    mesh = load_mesh(two_material_glb(), "pair.glb")
    board, _ = material(mesh, "checker")
    assert mesh.corner_uv is not None and mesh.corner_uv.dtype == np.float32
    assert mesh.corner_uv.shape == (len(mesh.faces), 3, 2)
    np.testing.assert_allclose(mesh.corner_uv[mesh.face_material == board], QUAD_UV[QUAD_FACES], atol=1e-6)
    np.testing.assert_array_equal(mesh.corner_uv[mesh.face_material != board], 0.0)  # no UVs there
    # the quad lies in z = 0 with uv = (x, y): every corner's UV is its position
    corners = mesh.vertices[mesh.faces[mesh.face_material == board]][..., :2]
    np.testing.assert_allclose(mesh.corner_uv[mesh.face_material == board], corners, atol=1e-6)


def test_everything_is_read_only() -> None:
    mesh = load_mesh(two_material_glb(), "pair.glb")
    texture = mesh.materials[0].texture
    assert texture is not None and mesh.corner_uv is not None
    arrays: list[np.ndarray[Any, Any]] = [mesh.corner_uv, mesh.face_material, mesh.face_part, texture.pixels]
    assert not any(a.flags.writeable for a in arrays)
    with pytest.raises(AttributeError):
        mesh.materials[0].name = "x"  # type: ignore[misc]


def test_factors_are_read_exactly_as_written_not_rounded_to_8_bits() -> None:
    def edit(doc: dict[str, Any]) -> None:
        material_named(doc, "red")["pbrMetallicRoughness"]["baseColorFactor"] = [0.123456, 0.5, 1.0, 0.25]

    mesh = load_mesh(edit_glb(two_material_glb(), edit), "pair.glb")
    assert material(mesh, "red")[1].base_color == (0.123456, 0.5, 1.0, 0.25)


def test_masked_alpha_keeps_mode_cutoff_and_texture_alpha() -> None:
    data, pixels = masked_glb(cutoff=0.3)
    (leaf,) = load_mesh(data, "leaf.glb").materials
    assert leaf.alpha_mode is AlphaMode.MASK and leaf.alpha_cutoff == pytest.approx(0.3)
    assert leaf.texture is not None
    np.testing.assert_array_equal(leaf.texture.pixels[..., 3], pixels[..., 3])
    assert leaf.texture.pixels[:, :4, 3].max() == 0 and leaf.texture.pixels[:, 4:, 3].min() == 255


def test_blend_is_recorded_and_unlit_is_read() -> None:
    def edit(doc: dict[str, Any]) -> None:
        material_named(doc, "red")["alphaMode"] = "BLEND"
        material_named(doc, "checker")["extensions"] = {"KHR_materials_unlit": {}}
        use_extension(doc, "KHR_materials_unlit")

    mesh = load_mesh(edit_glb(two_material_glb(), edit), "pair.glb")
    assert material(mesh, "red")[1].alpha_mode is AlphaMode.BLEND
    assert material(mesh, "checker")[1].unlit and not material(mesh, "red")[1].unlit


def test_sampler_wrap_and_filters_are_read() -> None:
    def edit(doc: dict[str, Any]) -> None:
        doc["samplers"] = [{"wrapS": 33071, "wrapT": 33648, "minFilter": 9728, "magFilter": 9728}]
        doc["textures"][0]["sampler"] = 0

    (texture,) = [m.texture for m in load_mesh(edit_glb(two_material_glb(), edit), "a.glb").materials if m.texture]
    assert texture.sampler.wrap_s is Wrap.CLAMP_TO_EDGE and texture.sampler.wrap_t is Wrap.MIRRORED_REPEAT
    assert texture.sampler.min_filter is Filter.NEAREST and texture.sampler.mag_filter is Filter.NEAREST


def test_unsaid_sampler_is_repeat_with_mipmapped_linear_filters() -> None:
    texture = material(load_mesh(two_material_glb(), "a.glb"), "checker")[1].texture
    assert texture is not None
    assert texture.sampler.wrap_s is Wrap.REPEAT and texture.sampler.wrap_t is Wrap.REPEAT
    assert texture.sampler.min_filter is Filter.LINEAR_MIPMAP_LINEAR and texture.sampler.mag_filter is Filter.LINEAR
    np.testing.assert_array_equal(texture.uv_transform, np.eye(3))


def test_khr_texture_transform_becomes_the_uv_matrix() -> None:
    transform = {"offset": [0.25, 0.5], "rotation": math.pi / 2, "scale": [2.0, 0.5]}

    def edit(doc: dict[str, Any]) -> None:
        texture_info(doc, "checker")["extensions"] = {"KHR_texture_transform": transform}
        use_extension(doc, "KHR_texture_transform")

    texture = material(load_mesh(edit_glb(two_material_glb(), edit), "a.glb"), "checker")[1].texture
    assert texture is not None
    # T R S with R = [[c, s], [-s, c]]: (1, 0) scales to (2, 0), turns to (0, -2), moves to (0.25, -1.5)
    np.testing.assert_allclose(texture.uv_transform @ [1.0, 0.0, 1.0], [0.25, -1.5, 1.0], atol=1e-12)
    np.testing.assert_allclose(texture.uv_transform @ [0.0, 0.0, 1.0], [0.25, 0.5, 1.0])
    np.testing.assert_allclose(texture.uv_transform, uv_transform(transform))
    assert not texture.uv_transform.flags.writeable


def test_uv_transform_flipping_t_is_the_bottom_left_origin() -> None:
    # the extension's own example: offset (0, 1), scale (1, -1) maps v to 1 - v
    np.testing.assert_allclose(uv_transform({"offset": [0, 1], "scale": [1, -1]}) @ [0.3, 0.2, 1], [0.3, 0.8, 1])


def test_a_second_uv_set_is_not_read_and_says_so() -> None:
    def edit(doc: dict[str, Any]) -> None:
        texture_info(doc, "checker")["texCoord"] = 1

    mesh = load_mesh(edit_glb(two_material_glb(), edit), "a.glb")
    assert material(mesh, "checker")[1].texture is None
    assert any("TEXCOORD_1" in w and "'checker'" in w for w in mesh.warnings)


def test_vertex_colors_color_0_are_kept_per_corner() -> None:
    box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    colors = (np.arange(32).reshape(8, 4) * 8).astype(np.uint8)
    box.visual = trimesh.visual.ColorVisuals(box, vertex_colors=colors)
    mesh = load_mesh(export(box, "glb"), "box.glb")
    assert mesh.corner_color is not None and mesh.corner_color.shape == (12, 3, 4)
    expected = {tuple(p): c / 255 for p, c in zip(box.vertices.tolist(), colors, strict=True)}
    positions = mesh.vertices[mesh.faces].reshape(-1, 3).tolist()
    want = np.array([expected[tuple(p)] for p in positions]).reshape(12, 3, 4)
    np.testing.assert_allclose(mesh.corner_color, want, atol=1e-7)
    assert mesh.materials == () and (mesh.face_material == -1).all()


def test_primitives_of_one_mesh_are_one_part_named_after_the_node() -> None:
    def edit(doc: dict[str, Any]) -> None:  # both primitives into the first node's mesh
        doc["meshes"][0]["primitives"] += doc["meshes"][1]["primitives"]
        doc["nodes"][0]["name"] = "table"
        doc["nodes"][0].pop("children")
        doc["nodes"] = doc["nodes"][:1]

    mesh = load_mesh(edit_glb(two_material_glb(), edit), "a.glb")
    assert mesh.parts == ("table",)
    assert sorted(m.name for m in mesh.materials) == ["checker", "red"]
    assert len(mesh.faces) == 14


def test_unnamed_materials_get_their_index_as_name() -> None:
    def edit(doc: dict[str, Any]) -> None:
        del material_named(doc, "red")["name"]

    assert [m.name for m in load_mesh(edit_glb(two_material_glb(), edit), "a.glb").materials] == [
        "checker",
        "material 1",
    ]


def test_gltf_zip_reads_its_buffers_and_texture_from_a_folder() -> None:
    mesh = load_mesh(gltf_zip(folder="scene/"), "upload.zip")
    assert mesh.source_format == "gltf" and mesh.warnings == ()
    board = material(mesh, "checker")[1]
    assert board.texture is not None and board.texture.name == "textures/checker.png"
    np.testing.assert_array_equal(board.texture.pixels, checker(8))
    assert mesh.parts == ("checker_quad", "red_box") and len(mesh.faces) == 14


def test_gltf_zip_without_its_texture_warns_and_keeps_the_flat_color() -> None:
    data = gltf_zip(folder="")
    members = _members(data)
    del members["textures/checker.png"]
    mesh = load_mesh(zip_files(members), "upload.zip")
    board = material(mesh, "checker")[1]
    assert board.texture is None and board.base_color == (1.0, 1.0, 1.0, 1.0)
    assert mesh.warnings == (
        "texture 'textures/checker.png' is not in the archive; its material keeps its flat color "
        "(add it to the archive with a path relative to the model)",
    )


def test_gltf_zip_without_a_buffer_is_refused_naming_it() -> None:
    members = _members(gltf_zip(folder=""))
    del members["gltf_buffer_0.bin"]
    with pytest.raises(MeshError, match="external buffer 'gltf_buffer_0.bin' that is not in the archive"):
        load_mesh(zip_files(members), "upload.zip")


def test_single_gltf_with_an_image_file_warns_that_it_needs_a_zip() -> None:
    members = _members(gltf_zip(folder=""))
    doc = json.loads(members["model.gltf"])
    for buffer in doc["buffers"]:
        raw = members[buffer["uri"]]
        buffer["uri"] = "data:application/octet-stream;base64," + base64.b64encode(raw).decode()
    mesh = load_mesh(json.dumps(doc).encode(), "model.gltf")
    assert material(mesh, "checker")[1].texture is None
    assert mesh.warnings == (
        "texture 'textures/checker.png' is not in the upload; its material keeps its flat color "
        "(upload a .zip holding the model and the files it references)",
    )


def _members(data: bytes) -> dict[str, bytes]:
    archive = zipfile.ZipFile(io.BytesIO(data))
    return {name: archive.read(name) for name in archive.namelist()}


def test_parsing_decodes_no_texture(monkeypatch: pytest.MonkeyPatch) -> None:
    decodes: list[object] = []
    load = PIL.ImageFile.ImageFile.load

    def counting(self: PIL.ImageFile.ImageFile) -> object:
        decodes.append(self)
        return load(self)

    monkeypatch.setattr(PIL.ImageFile.ImageFile, "load", counting)
    for data, name in ((two_material_glb(), "a.glb"), (gltf_zip(), "a.zip"), (obj_zip(), "b.zip")):
        mesh = load_mesh(data, name)
        assert decodes == [], name
        assert any(m.texture is not None for m in mesh.materials)


def test_specular_glossiness_materials_use_trimesh_conversion_to_base_color() -> None:
    def edit(doc: dict[str, Any]) -> None:
        red = material_named(doc, "red")
        del red["pbrMetallicRoughness"]
        gloss = {"diffuseFactor": [0.2, 0.4, 0.6, 1.0], "specularFactor": [0, 0, 0]}
        red["extensions"] = {"KHR_materials_pbrSpecularGlossiness": gloss}
        board = material_named(doc, "checker")
        diffuse = board.pop("pbrMetallicRoughness")["baseColorTexture"]
        board["extensions"] = {"KHR_materials_pbrSpecularGlossiness": {"diffuseTexture": diffuse}}
        use_extension(doc, "KHR_materials_pbrSpecularGlossiness")

    mesh = load_mesh(edit_glb(two_material_glb(), edit), "a.glb")
    assert material(mesh, "red")[1].base_color == pytest.approx((0.2, 0.4, 0.6, 1.0), abs=0.03)
    assert material(mesh, "checker")[1].texture is not None and mesh.warnings == ()


def test_materials_sharing_a_texture_share_one_decode() -> None:
    def edit(doc: dict[str, Any]) -> None:
        red = material_named(doc, "red")["pbrMetallicRoughness"]
        red["baseColorTexture"] = dict(texture_info(doc, "checker"))
        red["baseColorFactor"] = [1.0, 0.0, 0.0, 1.0]
        quad = doc["meshes"][0]["primitives"][0]  # the box becomes a second, red-tinted quad with UVs
        doc["meshes"][1]["primitives"] = [dict(quad, material=doc["materials"].index(material_named(doc, "red")))]

    mesh = load_mesh(edit_glb(two_material_glb(), edit), "a.glb")
    board, red = material(mesh, "checker")[1], material(mesh, "red")[1]
    assert board.texture is not None and board.texture is red.texture
    assert red.base_color == (1.0, 0.0, 0.0, 1.0)

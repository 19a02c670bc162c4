"""renderer.assets.scene through load_mesh: PLY and OFF colors per corner, 3MF objects as parts,
appearance dropped with degenerate faces, and Mesh's defaults for code that builds one."""

from __future__ import annotations

import io
import zipfile

import numpy as np
import pytest
import trimesh
from assetgen import (
    CORNERS,
    PLY_COLORS,
    THREEMF_BASE,
    colored_3mf,
    corner_index,
    export,
    face_colored_ply,
    moved,
    vertex_colored_ply,
    zip_files,
)

from renderer.mesh import Mesh, load_mesh
from renderer.prepared import PreparedMesh


def test_ply_vertex_colors_stay_with_their_corner() -> None:
    mesh = load_mesh(vertex_colored_ply(), "cube.ply")
    assert mesh.corner_color is not None and mesh.corner_color.dtype == np.float32
    assert mesh.corner_color.shape == (12, 3, 4) and not mesh.corner_color.flags.writeable
    corners = mesh.vertices[mesh.faces]  # (12, 3, 3), each a cube corner
    np.testing.assert_array_equal(np.abs(corners), 1.0)
    want = PLY_COLORS[corner_index(corners.reshape(-1, 3))].reshape(12, 3, 4) / np.float32(255)
    np.testing.assert_array_equal(mesh.corner_color, want.astype(np.float32))
    assert mesh.parts == ("mesh",) and mesh.materials == () and mesh.corner_uv is None


def test_ply_face_colors_fill_all_three_corners() -> None:
    data, colors = face_colored_ply()
    mesh = load_mesh(data, "cube.ply")
    assert mesh.corner_color is not None
    want = np.repeat(colors[:, None, :] / np.float32(255), 3, axis=1).astype(np.float32)
    np.testing.assert_array_equal(mesh.corner_color, want)


def test_coff_vertex_colors_are_read_as_bytes_or_floats() -> None:
    as_bytes = b"COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 51\n3 0 1 2\n"
    as_floats = b"COFF\n3 1 0\n0 0 0 1 0 0\n1 0 0 0 1.0 0\n0 1 0 0 0 1e0\n3 0 1 2\n"
    corners = load_mesh(as_bytes, "tri.off").corner_color
    assert corners is not None
    np.testing.assert_allclose(corners[0], np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 0.2]]), atol=1e-7)
    corners = load_mesh(as_floats, "tri.off").corner_color
    assert corners is not None
    np.testing.assert_allclose(corners[0], [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])
    assert load_mesh(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off").corner_color is None


def test_3mf_objects_are_parts() -> None:
    scene = trimesh.Scene()
    for name, dx in (("bracket", -3.0), ("bolt", 3.0)):
        scene.add_geometry(trimesh.creation.box(), node_name=name, geom_name=name, transform=moved(dx))
    mesh = load_mesh(export(scene, "3mf"), "part.3mf")
    assert sorted(mesh.parts) == ["bolt", "bracket"]
    assert np.bincount(mesh.face_part).tolist() == [12, 12]


def test_degenerate_faces_drop_their_appearance_and_unused_materials() -> None:
    text = (
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
        "o keep\nusemtl good\nf 1/1 2/2 3/3\no gone\nusemtl flat\nf 1/1 2/2 4/3\n"
    )
    mtl = "newmtl good\nKd 1 0 0\nnewmtl flat\nKd 0 1 0\n"
    mesh = load_mesh(zip_files({"m.obj": text.encode(), "m.mtl": mtl.encode()}), "m.zip")
    assert mesh.faces.shape == (1, 3)  # 1 2 4 is collinear
    assert [m.name for m in mesh.materials] == ["good"] and mesh.parts == ("keep",)
    np.testing.assert_array_equal(mesh.face_material, [0])
    np.testing.assert_array_equal(mesh.face_part, [0])
    assert mesh.corner_uv is not None and mesh.corner_uv.shape == (1, 3, 2)
    np.testing.assert_allclose(mesh.corner_uv[0], [[0, 1], [1, 1], [0, 0]])


def test_a_mesh_built_from_arrays_gets_no_appearance_and_one_part() -> None:
    vertices = CORNERS.astype(np.float32)
    faces = np.array([[0, 1, 3], [0, 3, 2]], np.int32)
    mesh = Mesh(vertices=vertices, faces=faces, content_hash="x", source_format="obj")
    assert mesh.corner_uv is None and mesh.corner_color is None and mesh.materials == ()
    np.testing.assert_array_equal(mesh.face_material, [-1, -1])
    np.testing.assert_array_equal(mesh.face_part, [0, 0])
    assert mesh.parts == ("mesh",) and mesh.warnings == ()
    assert not mesh.face_material.flags.writeable and not mesh.face_part.flags.writeable


def test_appearance_arrays_must_match_the_faces() -> None:
    vertices = CORNERS.astype(np.float32)
    faces = np.array([[0, 1, 3], [0, 3, 2]], np.int32)
    with pytest.raises(ValueError, match=r"Mesh.corner_uv has shape \(1, 3, 2\); 2 faces need \(2, 3, 2\)"):
        Mesh(
            vertices=vertices,
            faces=faces,
            content_hash="x",
            source_format="obj",
            corner_uv=np.zeros((1, 3, 2), np.float32),
        )


def test_3mf_base_materials_are_materials_and_color_groups_corner_colors() -> None:
    data, box_colors, quad_colors = colored_3mf()
    mesh = load_mesh(data, "part.3mf")
    assert mesh.parts == ("box", "quad") and mesh.corner_color is not None and mesh.warnings == ()
    assert [m.name for m in mesh.materials] == ["m0", "m1"]
    for material, rgba in zip(mesh.materials, THREEMF_BASE, strict=True):
        np.testing.assert_allclose(material.base_color, np.array(rgba) / 255, atol=1e-6)
    box = mesh.face_part == mesh.parts.index("box")
    assert box.sum() == 12 and (~box).sum() == 2
    # faces keep their file order through the merge (no face is degenerate)
    want = [THREEMF_BASE.index(c) for c in box_colors]
    assert mesh.face_material[box].tolist() == want and (mesh.face_material[~box] == -1).all()
    np.testing.assert_array_equal(mesh.corner_color[box], 1.0)  # the material carries the color
    np.testing.assert_allclose(mesh.corner_color[~box].reshape(-1, 4), np.array(quad_colors, np.float32) / 255,
                               atol=1e-6)


def test_3mf_material_boundaries_are_between_the_base_materials() -> None:
    prepared = PreparedMesh.build(load_mesh(colored_3mf()[0], "part.3mf"))
    edges = prepared.material_boundary
    faces = prepared.features.edge_faces[np.isin(
        prepared.features.edges.view([("a", edges.dtype), ("b", edges.dtype)]).ravel(),
        edges.view([("a", edges.dtype), ("b", edges.dtype)]).ravel())]
    materials = prepared.mesh.face_material[faces[:, :2]]
    assert len(edges) > 0 and (materials[:, 0] != materials[:, 1]).all()


def test_3mf_colors_from_a_texture_group_are_named_as_not_read() -> None:
    data, _, _ = colored_3mf()
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        members = {info.filename: archive.read(info) for info in archive.infolist()}
    model = members["3D/3dmodel.model"].decode()
    model = model.replace('<m:colorgroup id="2">', '<m:texture2dgroup id="5" texid="9"/><m:colorgroup id="2">')
    model = model.replace('pid="2" p1=', 'pid="5" p1=')
    members["3D/3dmodel.model"] = model.encode()
    mesh = load_mesh(zip_files(members), "part.3mf")
    assert any("'quad' is textured (texture2dgroup)" in w for w in mesh.warnings), mesh.warnings
    assert mesh.corner_color is None  # the quad's colors are not read
    assert len(mesh.materials) == 2  # the box keeps its base materials

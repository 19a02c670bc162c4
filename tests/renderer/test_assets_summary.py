"""renderer.assets.summary: the mesh info's materials, parts, colors, textures and warnings."""

from __future__ import annotations

from assetgen import obj_zip, two_material_glb, vertex_colored_ply
from meshgen import cube_obj

from renderer.assets import asset_summary
from renderer.assets.summary import color_hex
from renderer.mesh import load_mesh


def test_two_material_glb_summary() -> None:
    assert asset_summary(load_mesh(two_material_glb(), "pair.glb")) == {
        "materials": {
            "count": 2,
            "items": [
                {"name": "checker", "base_color": "#ffffff", "textured": True},
                {"name": "red", "base_color": "#cc3366", "textured": False},
            ],
        },
        "parts": [{"name": "checker_quad", "faces": 2}, {"name": "red_box", "faces": 12}],
        "vertex_colors": False,
        "textures": {"count": 1, "sizes": [[8, 8]]},
        "warnings": [],
    }


def test_summary_lists_warnings_and_vertex_colors() -> None:
    summary = asset_summary(load_mesh(obj_zip(texture=False), "table.zip"))
    assert summary["textures"] == {"count": 0, "sizes": []}
    assert [w.split(";")[0] for w in summary["warnings"]] == ["texture 'textures/checker.png' is not in the archive"]
    assert asset_summary(load_mesh(vertex_colored_ply(), "cube.ply"))["vertex_colors"] is True


def test_a_bare_mesh_has_one_part_and_nothing_else() -> None:
    summary = asset_summary(load_mesh(cube_obj(), "cube.obj"))
    assert summary["materials"] == {"count": 0, "items": []}
    assert summary["parts"] == [{"name": "mesh", "faces": 12}]
    assert summary["vertex_colors"] is False and summary["warnings"] == []


def test_color_hex_rounds_to_8_bits_and_clips() -> None:
    assert color_hex((0.8, 0.2, 0.4, 1.0)) == "#cc3366"
    assert color_hex((1.5, -1.0, 0.5, 0.0)) == "#ff0080"

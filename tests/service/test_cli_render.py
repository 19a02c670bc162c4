"""``inkmesh render``: a mesh file or a .zip of a model and its files to PNG/SVG, in-process."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
import trimesh
from assetgen import obj_zip, zip_files
from meshgen import cube_obj, export_bytes
from PIL import Image

from service.cli import main


def test_renders_an_obj_mtl_png_zip_in_its_own_colors(tmp_path: Path) -> None:
    (tmp_path / "model.zip").write_bytes(obj_zip())
    out = tmp_path / "out.png"
    assert main(["render", str(tmp_path / "model.zip"), "-o", str(out), "--preset", "flat",
                 "--params", '{"output": {"width": 96, "height": 96}}']) == 0
    pixels = Image.open(io.BytesIO(out.read_bytes())).convert("RGB")
    colors = {c for _, c in pixels.getcolors(96 * 96) or []}
    assert len(colors) > 3  # the MTL's colors and the texture, not one uniform fill


def test_a_zip_with_two_models_needs_model(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    archive = tmp_path / "two.zip"
    archive.write_bytes(zip_files({"a.obj": cube_obj(1.0), "b/b.obj": cube_obj(2.0)}))
    out = tmp_path / "out.png"
    assert main(["render", str(archive), "-o", str(out)]) == 1
    message = capsys.readouterr().err
    assert "a.obj" in message and "b/b.obj" in message and "model" in message
    assert main(["render", str(archive), "-o", str(out), "--model", "b/b.obj"]) == 0 and out.stat().st_size > 0


@pytest.mark.parametrize(("suffix", "pil_format"), [("webp", "WEBP"), ("apng", "PNG")])
def test_an_animated_extension_renders_the_turntable_as_an_animation(tmp_path: Path, suffix: str, pil_format: str) -> None:
    (tmp_path / "box.obj").write_bytes(export_bytes(trimesh.creation.box(extents=(2.0, 1.0, 0.5)), "obj"))
    out = tmp_path / f"spin.{suffix}"
    params = '{"turntable": {"frames": 4}, "output": {"width": 48, "height": 48, "fps": 8}}'
    assert main(["render", str(tmp_path / "box.obj"), "-o", str(out), "--params", params]) == 0
    animation = Image.open(io.BytesIO(out.read_bytes()))
    assert animation.format == pil_format and animation.n_frames == 4


def test_a_png_sheet_and_an_svg_three_view_from_the_extension(tmp_path: Path) -> None:
    (tmp_path / "cube.obj").write_bytes(cube_obj())
    sheet = tmp_path / "sheet.png"
    params = '{"views": [{"azimuth": 0}, {"azimuth": 90}], "output": {"layout": "sheet", "width": 40, "height": 30}}'
    assert main(["render", str(tmp_path / "cube.obj"), "-o", str(sheet), "--params", params]) == 0
    assert Image.open(io.BytesIO(sheet.read_bytes())).size == (80, 30)
    drawing = tmp_path / "drawing.svg"
    assert main(["render", str(tmp_path / "cube.obj"), "-o", str(drawing), "--preset", "three_view"]) == 0
    assert 'id="view-front"' in drawing.read_text() and 'id="view-top"' in drawing.read_text()


def test_an_unknown_extension_names_the_formats(tmp_path: Path) -> None:
    (tmp_path / "cube.obj").write_bytes(cube_obj())
    with pytest.raises(SystemExit, match=r"\.png, \.svg, \.webp, \.apng"):
        main(["render", str(tmp_path / "cube.obj"), "-o", str(tmp_path / "out.gif")])

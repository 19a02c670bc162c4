"""``inkmesh render``: a mesh file or a .zip of a model and its files to PNG/SVG, in-process."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from assetgen import obj_zip, zip_files
from meshgen import cube_obj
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

"""Asset-colored fills are drawn with the program their mesh needs: with the vertex-color
varying only for meshes that have vertex colors. Without them every corner is white, so the
leaner program must draw the same pixels as the one that reads the (white) colors."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from assetgen import two_material_glb, vertex_colored_ply

import renderer.raster.passes.fill as fill_pass
from api_schemas.request import RenderRequest

SIZE = 128


def _request(mode: str, **lines: Any) -> RenderRequest:
    return RenderRequest.model_validate({
        "output": {"width": SIZE, "height": SIZE, "antialias": 4},
        "fill": {"mode": mode, "source": "asset"},
        "lines": {"silhouette": {"enabled": False}, "crease": {"enabled": False}, **lines}})


def _forcing_vertex_colors(monkeypatch: pytest.MonkeyPatch) -> None:
    real = fill_pass.fill_program

    def with_colors(*args: Any, **kwargs: Any) -> Any:
        if kwargs.get("asset"):
            kwargs["vertex_color"] = True
        return real(*args, **kwargs)

    monkeypatch.setattr(fill_pass, "fill_program", with_colors)


@pytest.mark.parametrize("mode", ["flat", "lambert", "toon", "gooch"])
def test_a_textured_mesh_without_vertex_colors_draws_as_with_white_ones(  # type: ignore[no-untyped-def]
        renderer, monkeypatch: pytest.MonkeyPatch, mode: str) -> None:
    prepared = renderer.load(two_material_glb(), "two.glb")
    assert prepared.mesh.corner_color is None
    lean = renderer.render(prepared, _request(mode)).image
    _forcing_vertex_colors(monkeypatch)
    reading = renderer.render(prepared, _request(mode)).image
    assert len(np.unique(lean.reshape(-1, 4), axis=0)) > 4  # texture and materials drawn
    assert np.array_equal(lean, reading)


def test_the_program_reads_vertex_colors_where_the_mesh_has_them(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load(vertex_colored_ply(), "colored.ply")
    assert prepared.mesh.corner_color is not None
    image = renderer.render(prepared, _request("flat")).image
    object_pixels = image[image[..., :3].min(axis=2) < 250][:, :3]
    # a vertex-colored cube in flat: several saturated colors, not one material color
    assert len(np.unique(object_pixels // 32, axis=0)) >= 3

"""Renderer: caches by content hash, provenance in every PNG, PNG output readable."""

from __future__ import annotations

import io
import json

import numpy as np
from meshgen import cube_obj
from PIL import Image

from api_schemas.request import RenderRequest
from renderer.raster.png import read_png_text


def test_same_bytes_twice_hit_the_feature_cache(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    data = (meshes_dir / "teapot.obj").read_bytes()
    first = renderer.load(data, "teapot.obj")
    hits = renderer.meshes.hits
    second = renderer.load(data, "teapot.obj")
    assert second is first and renderer.meshes.hits == hits + 1


def test_png_carries_provenance_that_maps_3d_to_pixels(renderer) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load(cube_obj(2.0), "cube.obj")
    request = RenderRequest.model_validate({"output": {"width": 200, "height": 100}, "preset": "flat"})
    png = renderer.render(prepared, request).png()
    image = Image.open(io.BytesIO(png))
    assert image.size == (200, 100) and image.mode == "RGBA"
    meta = json.loads(read_png_text(png)["inkmesh"])
    assert RenderRequest.model_validate(meta["request"]) == request
    assert meta["renderer"] and meta["version"]
    mvp = np.array(meta["projection"]) @ np.array(meta["view"])
    # The cube's centre projects to the image centre; all corners land inside the image.
    clip = mvp @ np.array([0.0, 0.0, 0.0, 1.0])
    assert np.allclose(clip[:2] / clip[3], 0.0, atol=1e-6)
    corners = np.array([[x, y, z, 1.0] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) @ mvp.T
    assert np.all(np.abs(corners[:, :3] / corners[:, 3:]) < 1)


def test_image_row_zero_is_the_top(renderer) -> None:  # type: ignore[no-untyped-def]
    # A cube seen from straight above the +y side... from the front with the light from above:
    # the top face (y = +1) is lit, so with elevation 45 the upper half is brighter on average.
    prepared = renderer.load(cube_obj(2.0), "cube.obj")
    request = RenderRequest.model_validate({
        "output": {"width": 64, "height": 64, "antialias": 1},
        "camera": {"azimuth": 0.0, "elevation": 45.0},
        "fill": {"mode": "lambert", "ambient": 0.0},
        "light": {"direction": [0.0, 1.0, 0.0], "space": "world"},
        "lines": {"silhouette": {"enabled": False}, "crease": {"enabled": False}},
    })
    image = renderer.render(prepared, request).image.astype(int)
    top, bottom = image[8:28, 24:40, 0].mean(), image[40:56, 24:40, 0].mean()
    assert top > bottom + 50

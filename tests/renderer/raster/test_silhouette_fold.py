"""The texture silhouette drawn inside the fill's own pass (``fill_<mode>_sil``): which
fills carry it, and the ink it draws against the separate pass and against the blend of
one visible surface."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from meshgen import uv_sphere_obj

import renderer.raster.frame as frame
from api_schemas.fill import HatchFill, LambertFill, NoFill, ToonFill
from api_schemas.lines import BackfaceFill, TextureSilhouette
from renderer.plan import Ink, PolygonOffset, SilhouettePass, SurfacePlan
from renderer.raster.passes.silhouette_texture import folds_into_fill

SIZE = 256
NO_LINES = {"crease": {"enabled": False}, "boundary": {"enabled": False}}
INK = Ink(2.0, "#000000", (0.0, 0.0, 0.0, 1.0))
TEXTURE = SilhouettePass(TextureSilhouette(), INK, 0.0)


def _surface(**kw: Any) -> SurfacePlan:
    base: dict[str, Any] = {"method": "fill", "fill": ToonFill(), "writes_depth": True,
                            "offset": PolygonOffset(1.0, 1.0)}
    return SurfacePlan(**{**base, **kw})


def test_uniform_lit_fills_writing_depth_carry_the_texture_silhouette() -> None:
    assert folds_into_fill(_surface(), TEXTURE)
    assert folds_into_fill(_surface(fill=LambertFill(), method="texture_wireframe"), TEXTURE)


@pytest.mark.parametrize("case", ["asset", "hatch", "none", "xray", "stencil", "other method", "no pass"])
def test_other_surfaces_keep_the_separate_pass(case: str) -> None:
    surface, sil = {
        "asset": (_surface(asset=True), TEXTURE),
        "hatch": (_surface(fill=HatchFill()), TEXTURE),
        "none": (_surface(fill=NoFill(), method="none"), TEXTURE),
        "xray": (_surface(writes_depth=False), TEXTURE),
        "stencil": (_surface(method="stencil_wireframe"), TEXTURE),
        "other method": (_surface(), SilhouettePass(BackfaceFill(), INK, 2.0)),
        "no pass": (_surface(), None),
    }[case]
    assert not folds_into_fill(surface, sil)


def _request(color: str, antialias: int = 1, lines: dict[str, Any] = NO_LINES) -> dict[str, Any]:
    return {"output": {"width": SIZE, "height": SIZE, "antialias": antialias},
            "fill": {"mode": "flat", "color": "#ffffff"},
            "lines": {**lines, "silhouette": {"method": "texture", "width": 3.0, "color": color}}}


@pytest.mark.parametrize("antialias", [1, 4])
def test_folded_ink_matches_the_separate_pass_on_a_sphere(scene, monkeypatch: pytest.MonkeyPatch,  # type: ignore[no-untyped-def]
                                                          antialias: int) -> None:
    s = scene(uv_sphere_obj(48, 96))
    folded, _ = s.render(_request("#000000", antialias))
    monkeypatch.setattr(frame, "folds_into_fill", lambda surface, sil: False)
    separate, _ = s.render(_request("#000000", antialias))
    diff = np.abs(folded.astype(int) - separate.astype(int)).max(axis=2)
    assert (folded[..., :3] < 128).any(axis=2).sum() > 200  # a ring was drawn
    assert (diff <= 1).mean() >= 0.999, f"{(diff > 1).sum()} pixels differ by more than one level"


@pytest.mark.parametrize("mesh", ["fandisk.obj", "stanford-bunny.obj"])
def test_translucent_ink_is_blended_once_over_the_visible_surface(scene, mesh: str) -> None:  # type: ignore[no-untyped-def]
    # Half-transparent black over white: one "over" gives at least 255 / 2 at every pixel.
    # With lines drawn the fill is pushed back further than the lines' offset, and the
    # separate pass (depth-tested against it) also inked the back faces just behind the
    # outline, blending two or three times (down to 15 on the bunny at 512 px). White
    # creases and boundaries only lighten what they cover.
    s = scene(mesh)
    white = {"crease": {"color": "#ffffff"}, "boundary": {"color": "#ffffff"}}
    image, _ = s.render(_request("#00000080", lines=white))
    alpha = 128 / 255
    floor = np.floor(255 * (1 - alpha)) - 1
    inked = image[..., :3].min(axis=2)
    assert (inked < 250).sum() > 300  # the ring
    assert inked.min() >= floor

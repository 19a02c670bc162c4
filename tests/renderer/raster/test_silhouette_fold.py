"""Silhouette work done by the fill's own pass: the texture method's ink
(``fill_<mode>_sil``) and the image-space method's G-buffer (``fill_<mode>_gbuf``). Which
fills carry them, and what they draw against the separate passes and against the blend of
one visible surface."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from meshgen import uv_sphere_obj

import renderer.raster.frame as frame
from api_schemas.fill import HatchFill, LambertFill, NoFill, ToonFill
from api_schemas.lines import BackfaceFill, ImageSpace, TextureSilhouette
from renderer.plan import Ink, PolygonOffset, SilhouettePass, SurfacePlan
from renderer.raster.passes.image_space import gbuffer_in_fill
from renderer.raster.passes.silhouette_texture import folds_into_fill

SIZE = 256
NO_LINES = {"crease": {"enabled": False}, "boundary": {"enabled": False}}
INK = Ink(2.0, "#000000", (0.0, 0.0, 0.0, 1.0))
TEXTURE = SilhouettePass(TextureSilhouette(), INK, 0.0)
IMAGE = SilhouettePass(ImageSpace(), INK, 0.0)
SINGLE = SimpleNamespace(with_color=lambda texture: None)  # a target that takes a second attachment
MSAA = SimpleNamespace(with_color=None)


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


def test_single_sampled_uniform_fills_write_the_image_space_gbuffer() -> None:
    assert gbuffer_in_fill(SINGLE, _surface(), IMAGE)  # type: ignore[arg-type]
    assert gbuffer_in_fill(SINGLE, _surface(fill=LambertFill()), IMAGE)  # type: ignore[arg-type]


@pytest.mark.parametrize("case", ["msaa", "asset", "hatch", "none", "xray", "texture wire", "other method"])
def test_other_targets_and_surfaces_draw_their_own_gbuffer(case: str) -> None:
    target, surface, sil = {
        "msaa": (MSAA, _surface(), IMAGE),
        "asset": (SINGLE, _surface(asset=True), IMAGE),
        "hatch": (SINGLE, _surface(fill=HatchFill()), IMAGE),
        "none": (SINGLE, _surface(fill=NoFill(), method="none"), IMAGE),
        "xray": (SINGLE, _surface(writes_depth=False), IMAGE),
        "texture wire": (SINGLE, _surface(method="texture_wireframe"), IMAGE),
        "other method": (SINGLE, _surface(), TEXTURE),
    }[case]
    assert not gbuffer_in_fill(target, surface, sil)  # type: ignore[arg-type]


@pytest.mark.parametrize("mesh", ["sphere", "fandisk.obj", "stanford-bunny.obj"])
@pytest.mark.parametrize("offset", ["zero", "default"])
def test_image_space_edges_from_the_fill_gbuffer_match_the_separate_pass(  # type: ignore[no-untyped-def]
        scene, monkeypatch: pytest.MonkeyPatch, mesh: str, offset: str) -> None:
    # The texels are the same; only the fill's polygon offset (the G-buffer pass had none)
    # can make another surface win a pixel where two lie within the offset of each other
    # (grazing planes, the outline's inner side). With no offset nothing differs; with the
    # default one at most 0.5 % of the pixels.
    s = scene(uv_sphere_obj(48, 96)) if mesh == "sphere" else scene(mesh)
    lines: dict[str, Any] = {**NO_LINES, "silhouette": {"method": "image_space", "width": 2.0}}
    if offset == "zero":
        lines["offset"] = {"factor": 0, "units": 0}
    request = {"output": {"width": SIZE, "height": SIZE, "antialias": 1}, "fill": {"mode": "toon"}, "lines": lines}
    in_fill, _ = s.render(request)
    monkeypatch.setattr(frame, "carried_by_fill", lambda t, surface, sil: False)
    separate, _ = s.render(request)
    diff = np.abs(in_fill.astype(int) - separate.astype(int)).max(axis=2)
    assert (in_fill[..., :3] < 40).all(axis=2).sum() > 200  # edges were drawn
    if offset == "zero":
        assert diff.max() <= 1
    else:
        assert (diff <= 1).mean() >= 0.995, f"{(diff > 1).sum()} pixels differ by more than one level"


def _request(color: str, antialias: int = 1, lines: dict[str, Any] = NO_LINES) -> dict[str, Any]:
    return {"output": {"width": SIZE, "height": SIZE, "antialias": antialias},
            "fill": {"mode": "flat", "color": "#ffffff"},
            "lines": {**lines, "silhouette": {"method": "texture", "width": 3.0, "color": color}}}


@pytest.mark.parametrize("antialias", [1, 4])
def test_folded_ink_matches_the_separate_pass_on_a_sphere(scene, monkeypatch: pytest.MonkeyPatch,  # type: ignore[no-untyped-def]
                                                          antialias: int) -> None:
    s = scene(uv_sphere_obj(48, 96))
    folded, _ = s.render(_request("#000000", antialias))
    monkeypatch.setattr(frame, "carried_by_fill", lambda t, surface, sil: False)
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

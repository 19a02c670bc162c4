"""renderer.plan: the frame plan resolves a request once, for both pipelines."""

from __future__ import annotations

import pytest
from meshgen import cube_obj

from api_schemas.request import RenderRequest
from renderer.camera import make_view
from renderer.mesh import load_mesh
from renderer.plan import FramePlan, plan_frame
from renderer.prepared import PreparedMesh

CUBE = PreparedMesh.build(load_mesh(cube_obj(2.0), "cube.obj"))


def plan(params: dict, *, scale: int = 1, vector: bool = False) -> FramePlan:  # type: ignore[type-arg]
    request = RenderRequest.model_validate(params)
    view = make_view(request.camera, CUBE.center, CUBE.radius, 64, 64)
    return plan_frame(CUBE, request, view, scale=scale, vector=vector)


def test_widths_are_target_pixels() -> None:
    p = plan({"preset": "halo", "lines": {"crease": {"width": 3.0}, "halo": {"width": 2.0}}}, scale=2)
    crease = next(line for line in p.lines if line.kind == "crease")
    assert crease.ink.width == 6.0 and p.hidden.ink.width == 3.0
    assert p.halo is not None and p.halo.width == 4.0 and p.halo.thickness(6.0) == 14.0


@pytest.mark.parametrize(("mode", "removed", "drawn", "dash"), [
    ("off", True, False, 0.0), ("dashed", True, True, 12.0), ("faint", True, True, 0.0), ("show", False, False, 0.0),
])
def test_hidden_modes_are_booleans(mode: str, removed: bool, drawn: bool, dash: float) -> None:
    p = plan({"lines": {"hidden": {"mode": mode, "dash": 6.0}}}, scale=2)
    assert (p.hidden.removed, p.hidden.drawn, p.hidden.dash) == (removed, drawn, dash)
    assert p.surface.writes_depth == removed and p.surface.method == "fill"


def test_xray_with_no_fill_draws_no_surface() -> None:
    assert plan({"fill": {"mode": "none"}, "lines": {"hidden": {"mode": "show"}}}).surface.method == "none"


def test_fill_offset_scales_with_the_widest_line_beyond_the_request_bound() -> None:
    p = plan({"lines": {"offset": {"factor": 16.0, "units": 2.0}, "crease": {"width": 64.0}}})
    assert p.surface.offset.factor == 16.0 * (64.0 / 2 + 1) and p.surface.offset.units == 2.0
    assert (p.line_offset.factor, p.line_offset.units) == (16.0, 2.0)  # as requested, for passes


@pytest.mark.parametrize("method", ["stencil", "texture"])
def test_surface_wireframe_methods_draw_their_own_visible_lines(method: str) -> None:
    p = plan({"lines": {"wireframe": {"enabled": True, "method": method, "width": 2.0}}}, scale=2)
    wire = next(line for line in p.lines if line.kind == "wireframe")
    assert p.surface.method == f"{method}_wireframe" and not wire.by_lines
    assert p.surface.wire is not None and p.surface.wire.width == 4.0
    xray = plan({"lines": {"wireframe": {"enabled": True, "method": method}, "hidden": {"mode": "show"}}})
    assert xray.surface.method == "fill" and all(line.by_lines for line in xray.lines)


def test_raster_silhouette_passes_become_edges_in_the_vector_plan() -> None:
    params = {"lines": {"silhouette": {"method": "backface_fill", "width": 3.0, "offset": 5.0}}}
    raster = plan(params, scale=2)
    assert raster.silhouette_pass is not None and raster.silhouette_pass.push == 10.0
    assert "silhouette" not in [line.kind for line in raster.lines]
    vector = plan(params, vector=True)
    assert vector.silhouette_pass is None
    sil = next(line for line in vector.lines if line.kind == "silhouette")
    assert sil.ink.width == 3.0 and len(sil.edges) > 0


def test_the_request_is_not_rewritten() -> None:
    request = RenderRequest.model_validate({"preset": "technical"})
    before = request.model_dump()
    view = make_view(request.camera, CUBE.center, CUBE.radius, 64, 64)
    plan_frame(CUBE, request, view, scale=2)
    plan_frame(CUBE, request, view, vector=True)
    assert request.model_dump() == before


def test_hatch_plan_resolves_bands_in_target_pixels() -> None:
    p = plan({"fill": {"mode": "hatch", "width": 1.5, "cross_from": 1, "angles": [0, 90, 45, 30]}}, scale=2)
    h = p.surface.hatch
    assert h is not None and not h.object and h.ink.width == 3.0
    assert h.spacing.tolist() == [12.0, 18.0, 27.0, 0.0]  # 4 x width x 1.5^k, lightest blank, x scale
    assert h.crossed.tolist() == [True, False, False, False]
    assert h.angle[1] == pytest.approx(1.5707963)
    assert plan({"fill": {"mode": "toon"}}).surface.hatch is None


def test_object_hatch_spacing_is_model_units_per_pixel_at_the_centre() -> None:
    ortho = plan({"fill": {"mode": "hatch", "space": "object"}, "camera": {"projection": "orthographic"}})
    h = ortho.surface.hatch
    assert h is not None and h.object
    # orthographic fit: the half height spans radius x margin (1.1) model units over 32 pixels
    assert h.object_per_pixel == pytest.approx(CUBE.radius * 1.1 / 32)

"""The fill culls back faces where none can show: closed, outward-wound surfaces seen from
outside (``PreparedMesh.closed_outward``, ``camera.sphere_ahead``).

Oracles: the closedness is checked on hand-made boxes; the pixels of a culled frame against
the same frame drawn with culling forced off (monkeypatched) — identical without polygon
offset, and with the default offset differing only where the offset let a back face win the
depth test: on the outline's inner edge, never inside the surface or outside it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from meshgen import export_bytes
from scipy import ndimage  # type: ignore[import-untyped]

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.camera import make_view, sphere_ahead
from renderer.mesh import load_mesh
from renderer.prepared import PreparedMesh
from renderer.raster.passes import fill

NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}


def prepared_of(mesh: trimesh.Trimesh) -> PreparedMesh:
    return PreparedMesh.build(load_mesh(export_bytes(mesh, "ply"), "m.ply"))


def test_only_a_closed_outward_wound_surface_counts_as_closed() -> None:
    box = trimesh.creation.box()
    assert prepared_of(box).closed_outward
    inverted = box.copy()
    inverted.faces = inverted.faces[:, ::-1]
    assert not prepared_of(inverted).closed_outward  # inward: the back faces are the visible ones
    flipped = box.copy()
    faces = flipped.faces.copy()
    faces[0] = faces[0, ::-1]
    flipped.faces = faces
    assert not prepared_of(flipped).closed_outward  # one face wound against its neighbours
    assert not prepared_of(trimesh.Trimesh(box.vertices, box.faces[1:], process=False)).closed_outward  # a hole


def frames(renderer: Renderer, prepared: PreparedMesh, params: dict[str, Any],
           monkeypatch: pytest.MonkeyPatch) -> tuple[np.ndarray, np.ndarray]:
    """The frame as drawn (culled where allowed) and with culling forced off."""
    request = RenderRequest.model_validate({**params, "output": {"width": 384, "height": 384, "antialias": 1}})
    culled = renderer.render(prepared, request).image.astype(int)
    with monkeypatch.context() as m:
        m.setattr(fill, "_back_faces_hidden", lambda *args: False)
        whole = renderer.render(prepared, request).image.astype(int)
    return culled, whole


@pytest.mark.parametrize("mesh", ["spot.obj", "fandisk.obj"])
def test_culling_changes_no_pixel_without_polygon_offset(
        renderer: Renderer, meshes_dir: Path, mesh: str, monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    assert prepared.closed_outward
    culled, whole = frames(renderer, prepared, {"preset": "toon", "lines": {"offset": {"factor": 0, "units": 0}}},
                           monkeypatch)
    # a sample exactly on a fold, where front and back face tie in depth, may go either way
    ties = (culled != whole).any(axis=-1).sum()
    assert ties <= 3, ties


@pytest.mark.parametrize("mesh", ["spot.obj", "fandisk.obj"])
def test_with_the_offset_only_back_faces_winning_at_the_outline_go(
        renderer: Renderer, meshes_dir: Path, mesh: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """The fill's polygon offset grows with a face's slope, steepest at the outline: there a
    back face pushed back less than the front face before it could win a pixel (a lit back
    face's color on the dark side of the outline). Culling removes exactly those."""
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    culled, whole = frames(renderer, prepared, {"preset": "toon", "lines": NO_LINES}, monkeypatch)
    changed = (culled != whole).any(axis=-1)
    inside = culled[..., 3] > 0
    assert np.array_equal(inside, whole[..., 3] > 0)  # the outline itself does not move
    assert 0 < changed.sum() < 0.01 * inside.sum()
    # the silhouette edges (front meets back), drawn alone, 1 px wide: every change lies on them
    edges = renderer.render(prepared, RenderRequest.model_validate({
        "fill": {"mode": "none"}, "lines": {**NO_LINES, "silhouette": {"width": 1.0}, "hidden": {"mode": "show"}},
        "output": {"width": 384, "height": 384, "antialias": 1, "background": "transparent"}})).image[..., 3] > 0
    assert not (changed & ~ndimage.binary_dilation(edges, iterations=2)).any()


def test_open_meshes_and_an_eye_inside_are_drawn_whole(renderer: Renderer, meshes_dir: Path) -> None:
    """No cull where a back face can show: through a hole, or to an eye inside the mesh."""
    bunny = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    assert not bunny.closed_outward  # holes under it: back faces show through them
    spot = renderer.load((meshes_dir / "spot.obj").read_bytes(), "spot.obj")
    request = RenderRequest.model_validate({"camera": {"eye": [float(c) for c in spot.center],
                                                       "target": [float(spot.center[0]) + 1.0, float(spot.center[1]),
                                                                  float(spot.center[2])]}})
    view = make_view(request.camera, spot.center, spot.radius, 64, 64)
    assert not sphere_ahead(view, spot.center, spot.radius)

    orbit = make_view(RenderRequest.model_validate({}).camera, spot.center, spot.radius, 64, 64)
    assert sphere_ahead(orbit, spot.center, spot.radius)


def test_a_piece_wound_inward_beside_an_outward_one_is_not_culled(renderer: Renderer) -> None:
    """The volume is judged per connected piece: a small box wound inward beside a big
    outward one leaves the total volume positive, yet its back faces are the ones that show."""
    big = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    small = trimesh.creation.box(extents=(0.5, 0.5, 0.5))
    small.apply_translation((2.0, 0.0, 0.0))
    small.faces = small.faces[:, ::-1]
    both = trimesh.util.concatenate([big, small])
    prepared = prepared_of(both)
    assert not prepared.closed_outward
    outward = small.copy()
    outward.faces = outward.faces[:, ::-1]
    assert prepared_of(trimesh.util.concatenate([big, outward])).closed_outward
    # drawn: the inward box covers as many pixels as its outward twin
    request = RenderRequest.model_validate({"preset": "toon", "lines": NO_LINES,
                                            "output": {"width": 128, "height": 128, "antialias": 1,
                                                       "background": "transparent"}})
    inward_pixels = (renderer.render(prepared, request).image[..., 3] > 0).sum()
    twin = renderer.render(prepared_of(trimesh.util.concatenate([big, outward])), request).image[..., 3] > 0
    assert inward_pixels == twin.sum()

"""The item buffer (``renderer/gl/item_buffer.py``) in flushed runs, and its back faces: front
faces first, then only the back faces that may show, or none on a closed outward-wound
surface seen from outside.

Oracle: the same buffer drawn in one pass with every face in face order (``backs=None``), on
open and closed meshes, from the default view, from below (through the bunny's holes) and
from inside. Every pixel that differs must be a tie: its two faces, one front- and one
back-facing, have the same depth at the pixel's centre (their planes evaluated in float64
from the mesh), where one pass keeps the first drawn and the two passes keep the front face.
The runs against moderngl's one draw of every face: the same ids.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from item_reference import moderngl_items

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.camera import make_view, sphere_ahead
from renderer.gl.item_buffer import RUN_FACES, BackFaces, ItemTarget
from renderer.gl.shaders import uniform
from renderer.prepared import PreparedMesh

SIZE = 512
TIE = 2e-6  # window depth: a few steps of the 24-bit buffer, and llvmpipe's float planes
SNAP = 1 / 128  # pixels: twice the rasteriser's corner snapping (8 bits of subpixel)


def views(prepared: PreparedMesh) -> list[dict[str, Any]]:
    c, r = [float(x) for x in prepared.center], prepared.radius
    return [
        {},
        {"eye": [c[0] + 0.3 * r, c[1] - 2.5 * r, c[2] + 0.8 * r], "target": c},  # from below
        {"eye": c, "target": [c[0] + 1.0, c[1], c[2]]},  # from inside
    ]


def plane_depth(prepared: PreparedMesh, mvp: np.ndarray, faces: np.ndarray,
                px: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Window depth of each face's plane at the pixel centres ``px`` (k, 2; x right, y up),
    and how far it moves over a pixel (|dz/dx| + |dz/dy|)."""
    corners = prepared.mesh.vertices[prepared.mesh.faces[faces]].astype(np.float64)  # (k, 3, 3)
    clip = np.einsum("ij,kvj->kvi", mvp, np.concatenate([corners, np.ones((*corners.shape[:2], 1))], axis=-1))
    ndc = clip[..., :3] / clip[..., 3:]
    win = np.stack([(ndc[..., 0] + 1) * SIZE / 2, (ndc[..., 1] + 1) * SIZE / 2, (ndc[..., 2] + 1) / 2], axis=-1)
    a, b, c = win[:, 0], win[:, 1], win[:, 2]
    e1, e2, p = b - a, c - a, px - a[:, :2]
    det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    u = (p[:, 0] * e2[:, 1] - p[:, 1] * e2[:, 0]) / det
    v = (e1[:, 0] * p[:, 1] - e1[:, 1] * p[:, 0]) / det
    # the plane's gradient: dz = u' e1.z + v' e2.z for a unit step in x and in y
    dx = (e2[:, 1] * e1[:, 2] - e1[:, 1] * e2[:, 2]) / det
    dy = (e1[:, 0] * e2[:, 2] - e2[:, 0] * e1[:, 2]) / det
    return np.asarray(a[:, 2] + u * e1[:, 2] + v * e2[:, 2]), np.abs(dx) + np.abs(dy)


def facing(prepared: PreparedMesh, mvp: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Whether each face winds counter-clockwise on screen (GL's front)."""
    corners = prepared.mesh.vertices[prepared.mesh.faces[faces]].astype(np.float64)
    clip = np.einsum("ij,kvj->kvi", mvp, np.concatenate([corners, np.ones((*corners.shape[:2], 1))], axis=-1))
    xy = clip[..., :2] / clip[..., 3:]
    e1, e2 = xy[:, 1] - xy[:, 0], xy[:, 2] - xy[:, 0]
    return np.asarray(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] > 0)


@pytest.mark.parametrize("mesh", ["stanford-bunny.obj", "teapot.obj", "suzanne.obj", "fandisk.obj", "spot.obj"])
def test_the_nearest_face_is_one_pass_s_but_for_ties(renderer: Renderer, meshes_dir: Path, mesh: str) -> None:
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    culled = 0
    for camera in views(prepared):
        request = RenderRequest.model_validate({"camera": camera})
        view = make_view(request.camera, prepared.center, prepared.radius, SIZE, SIZE)
        hidden = prepared.closed_outward and sphere_ahead(view, prepared.center, prepared.radius)
        culled += hidden
        with renderer.current:
            target = renderer.items.get((SIZE, SIZE), lambda: ItemTarget(renderer.ctx, SIZE, SIZE))
            gpu, program = renderer._gpu(prepared), renderer.programs["item"]
            one = target.draw(program, gpu, view.mvp).copy()
            two = target.draw(program, gpu, view.mvp,
                              backs=BackFaces(renderer.programs, renderer.pass_cache, view, hidden=hidden))
        rows, cols = np.nonzero(one != two)
        assert len(rows) <= 24, (camera, len(rows))  # of 262k pixels
        if not len(rows):
            continue
        was, now = one[rows, cols].astype(np.int64) - 1, two[rows, cols].astype(np.int64) - 1
        assert (was >= 0).all() and (now >= 0).all(), "coverage changed, not only the face"
        px = np.stack([cols + 0.5, SIZE - rows - 0.5], axis=-1).astype(np.float64)
        mvp = view.mvp.astype(np.float64)
        assert not facing(prepared, mvp, was).any() and facing(prepared, mvp, now).all()
        (z0, slope0), (z1, slope1) = plane_depth(prepared, mvp, was, px), plane_depth(prepared, mvp, now, px)
        # a tie up to the rasteriser's snapping of the corners (1/256 px) along each plane
        assert (np.abs(z0 - z1) <= TIE + SNAP * np.maximum(slope0, slope1)).all(), (camera, z0 - z1)
    assert culled == (2 if prepared.closed_outward else 0)  # from inside: tested, not culled


def test_few_back_faces_reach_the_rasteriser(renderer: Renderer, meshes_dir: Path,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    """The open bunny from the default view: the back faces passed on (a GL query round the
    back-face pass) are those along the outline and under its holes, a small part of its
    ~35k."""
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    request = RenderRequest.model_validate({})
    view = make_view(request.camera, prepared.center, prepared.radius, 1024, 1024)
    passed: list[int] = []
    draw_backs = ItemTarget._draw_backs

    def counted(self: ItemTarget, *args: Any) -> None:
        query = renderer.ctx.query(primitives=True)
        with query:
            draw_backs(self, *args)
        passed.append(query.primitives)

    monkeypatch.setattr(ItemTarget, "_draw_backs", counted)
    with renderer.current:  # the renderer's pooled target (a released one leaves a GL error behind)
        target = renderer.items.get((1024, 1024), lambda: ItemTarget(renderer.ctx, 1024, 1024))
        target.draw(renderer.programs["item"], renderer._gpu(prepared), view.mvp,
                    backs=BackFaces(renderer.programs, renderer.pass_cache, view, hidden=False))
    assert len(passed) == 1
    assert 0 < passed[0] < 0.2 * len(prepared.mesh.faces), passed  # of 69k faces, half of them back faces


def test_runs_draw_what_one_draw_does(renderer: Renderer, meshes_dir: Path) -> None:
    """The pass in flushed runs (each run's first face added to gl_PrimitiveID) against
    moderngl's one draw of every face, on the bunny's 69k faces (five runs)."""
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    assert len(prepared.mesh.faces) > 4 * RUN_FACES
    view = make_view(RenderRequest.model_validate({}).camera, prepared.center, prepared.radius, SIZE, SIZE)
    with renderer.current:
        gpu, program = renderer._gpu(prepared), renderer.programs["item"]
        target = renderer.items.get((SIZE, SIZE), lambda: ItemTarget(renderer.ctx, SIZE, SIZE))
        got = target.draw(program, gpu, view.mvp)
        assert uniform(program, "u_first").value == 0  # left as a plain draw expects it
        want = moderngl_items(target, program, gpu, view.mvp)  # the reference: moderngl's own draw
    assert want.max() > 4 * RUN_FACES and np.array_equal(got, want)

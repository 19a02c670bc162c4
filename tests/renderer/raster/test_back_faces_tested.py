"""Open surfaces: front faces first, then only the back faces that may show
(``renderer/raster/passes/back_faces.py``).

Oracles: the same frame drawn in one pass with every face (the two-pass path monkeypatched
off), on open meshes from the default view, from below (through the bunny's holes), from
inside, with and without polygon offset, single- and multisampled: the same pixels but where a front and a back face
tie in depth (a sample on a fold's edge, coincident faces: the first drawn wins, and the
front faces now come first), at most a few dozen per frame — the same handful when the geometry
shader is made to pass every back face on, so none comes from the test itself; the count
of back faces the geometry shader passes on (a GL query) against the mesh's faces.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import moderngl
import numpy as np
import pytest

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.prepared import PreparedMesh
from renderer.raster.passes import fill

NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}


def both(renderer: Renderer, prepared: PreparedMesh, params: dict[str, Any], monkeypatch: pytest.MonkeyPatch,
         antialias: int, size: int = 384) -> tuple[np.ndarray, np.ndarray]:
    request = RenderRequest.model_validate({**params, "output": {"width": size, "height": size,
                                                                 "antialias": antialias}})
    two = renderer.render(prepared, request).image
    with monkeypatch.context() as m:
        m.setattr(fill, "_back_faces_tested", lambda *args: False)
        one = renderer.render(prepared, request).image
    return two, one


def views(prepared: PreparedMesh) -> list[dict[str, Any]]:
    c, r = [float(x) for x in prepared.center], prepared.radius
    return [
        {},
        {"camera": {"eye": [c[0] + 0.3 * r, c[1] - 2.5 * r, c[2] + 0.8 * r], "target": c}},  # from below
        {"camera": {"eye": c, "target": [c[0] + 1.0, c[1], c[2]]}},  # from inside
    ]


@pytest.mark.parametrize("antialias", [1, 4])
@pytest.mark.parametrize("mesh", ["stanford-bunny.obj", "teapot.obj"])
@pytest.mark.parametrize("params", [
    {"preset": "toon"},
    {"preset": "toon", "lines": {**NO_LINES, "offset": {"factor": 0, "units": 0}}},
    {"preset": "toon", "lines": {"offset": {"factor": 16, "units": 64}}},
    {"preset": "technical"},
    {"preset": "lambert"},
    {"preset": "hidden_line"},
], ids=["toon", "no-offset", "big-offset", "technical", "lambert", "hidden_line"])
def test_two_passes_draw_what_one_pass_does(renderer: Renderer, meshes_dir: Path, mesh: str, antialias: int,
                                            params: dict[str, Any], monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    assert not prepared.closed_outward
    for view in views(prepared):
        two, one = both(renderer, prepared, {**params, **view}, monkeypatch, antialias)
        ties = int((two != one).any(axis=-1).sum())
        # of 147k pixels; most from inside the teapot, whose lid and body meet face to face
        assert ties <= 48, (view, ties)


def test_most_back_faces_never_reach_the_rasteriser(renderer: Renderer, meshes_dir: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    """The bunny from the default view: the back faces passed on are those along the outline
    and under its holes, a small part of its ~35k back faces."""
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    passed: list[int] = []
    draw = fill.draw_in_scenes

    def counted(vao: moderngl.VertexArray, faces: int) -> None:
        if vao.program is renderer.programs["fill_toon_backs"]:
            query = renderer.ctx.query(primitives=True)
            with query:
                draw(vao, faces)
            passed.append(query.primitives)
        else:
            draw(vao, faces)

    monkeypatch.setattr(fill, "draw_in_scenes", counted)
    request = RenderRequest.model_validate({"preset": "toon", "output": {"width": 1024, "height": 1024,
                                                                         "antialias": 1}})
    renderer.render(prepared, request)
    assert len(passed) == 1
    assert 0 < passed[0] < 0.2 * len(prepared.mesh.faces), passed  # of 69k faces, half of them back faces

"""Occlusion tiles (``renderer/raster/passes/occlusion.py``): the line passes drop quads the
surface hides at every pixel they could touch.

Oracles: the tile map against numpy's max over the tiles of the depth buffer read back with
glReadPixels; every culled frame against the same frame with every quad drawn (the tiles
withheld by monkeypatching), pixel for pixel, over the line passes that test against them
(wireframe, creases, boundaries and silhouettes; back-face lines with the default and large
polygon offsets, wide lines, orthographic and wide-angle cameras, MSAA); and the quads
actually drawn counted with a primitives query.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import moderngl
import numpy as np
import pytest

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.gl import raw
from renderer.gl.targets import Sampling
from renderer.raster import frame, target
from renderer.raster.passes.occlusion import MIN_EDGES, TILE, OcclusionTiles, tile_grid
from renderer.raster.target import PassTarget

SIZE = 320
WIREFRAME = {"wireframe": {"enabled": True, "method": "polygon_offset"}}


def _request(params: dict[str, Any], size: int = SIZE) -> RenderRequest:
    output = {"width": size, "height": size, "antialias": 1, **params.get("output", {})}
    return RenderRequest.model_validate({**params, "output": output})


def _both(renderer: Renderer, prepared: Any, params: dict[str, Any], monkeypatch: pytest.MonkeyPatch,
          size: int = SIZE) -> tuple[np.ndarray, np.ndarray]:
    """The frame as drawn (culled, however few the edges) and with every quad drawn."""
    request = _request(params, size)
    with monkeypatch.context() as m:
        m.setattr(target, "MIN_EDGES", 0)
        culled = renderer.render(prepared, request).image
    with monkeypatch.context() as m:
        m.setattr(PassTarget, "occlusion_tiles", lambda self, edges: None)
        whole = renderer.render(prepared, request).image
    return culled, whole


def test_the_tile_map_holds_the_farthest_depth_of_each_tile(renderer: Renderer, meshes_dir: Path) -> None:
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    size = 203  # tiles cut by the frame's edges
    renderer.render(prepared, _request({"preset": "toon"}, size))
    with renderer.current:
        target = renderer.targets.get((size, size, Sampling(0, 1)), lambda: pytest.fail("no pooled target"))
        assert target.depth_texture is not None
        depth = np.frombuffer(target.fbo.read(components=1, attachment=-1, dtype="f4"), np.float32)
        depth = depth.reshape(size, size)  # row 0 at the bottom, as the tiles
        tiles = OcclusionTiles(renderer.ctx, renderer.programs, renderer.pass_cache, target.depth_texture,
                               target.size).texture()
        grid = tile_grid(target.size)
        got = np.frombuffer(tiles.read(), np.float32).reshape(grid[1], grid[0])
    padded = np.zeros((grid[1] * TILE, grid[0] * TILE), np.float32)
    padded[:size, :size] = depth
    expected = padded.reshape(grid[1], TILE, grid[0], TILE).max(axis=(1, 3))
    assert (depth < 1).mean() > 0.2 and (expected == 1).any()  # surface and background both
    np.testing.assert_allclose(got, expected, atol=1e-7)


_SAMPLE_COPY = """#version 330 core
uniform sampler2DMS u_depth;
uniform int u_sample;
out float out_depth;
void main() { out_depth = texelFetch(u_depth, ivec2(gl_FragCoord.xy), u_sample).r; }
"""
_FULLSCREEN = """#version 330 core
void main() {
    gl_Position = vec4(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0, 0.0, 1.0);
}
"""


def test_the_multisampled_tile_map_holds_the_farthest_sample_of_each_tile(
        renderer: Renderer, meshes_dir: Path) -> None:
    """Each sample's depth copied out by a program of the test's own, reduced by numpy."""
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    size, samples = 203, 4
    renderer.render(prepared, _request({"preset": "toon", "output": {"antialias": samples}}, size))
    ctx = renderer.ctx
    with renderer.current:
        target = renderer.targets.get((size, size, Sampling(samples, 1)), lambda: pytest.fail("no pooled target"))
        copy = ctx.program(vertex_shader=_FULLSCREEN, fragment_shader=_SAMPLE_COPY)
        out = ctx.texture((size, size), 1, dtype="f4")
        fbo = ctx.framebuffer(color_attachments=[out])
        per_sample = []
        for sample in range(samples):
            fbo.use()
            copy["u_sample"].value = sample  # type: ignore[union-attr]
            copy["u_depth"].value = 0  # type: ignore[union-attr]
            raw.bind_texture(0, target.depth_texture, samples)
            vao = ctx.vertex_array(copy, [])
            vao.render(moderngl.TRIANGLES, vertices=3)
            vao.release()
            raw.bind_texture(0, 0, samples)
            per_sample.append(np.frombuffer(out.read(), np.float32).reshape(size, size))
        for obj in (vao, fbo, out, copy):
            obj.release()
        tiles = OcclusionTiles(ctx, renderer.programs, renderer.pass_cache, target.depth_texture,
                               target.size, samples).texture()
        grid = tile_grid(target.size)
        got = np.frombuffer(tiles.read(), np.float32).reshape(grid[1], grid[0])
    depth = np.max(per_sample, axis=0)
    assert (np.ptp(per_sample, axis=0) > 0).sum() > 100  # the samples differ along the outline
    padded = np.zeros((grid[1] * TILE, grid[0] * TILE), np.float32)
    padded[:size, :size] = depth
    expected = padded.reshape(grid[1], TILE, grid[0], TILE).max(axis=(1, 3))
    np.testing.assert_allclose(got, expected, atol=1e-7)


CASES: dict[str, tuple[str, dict[str, Any]]] = {
    "bunny wireframe": ("stanford-bunny.obj", {"lines": WIREFRAME}),
    "bunny wireframe, 403 x 181": ("stanford-bunny.obj", {"lines": WIREFRAME, "output": {"width": 403, "height": 181}}),
    "bunny wireframe, wide": ("stanford-bunny.obj", {"lines": {"wireframe": {"enabled": True, "width": 4.0}}}),
    "bunny back-face lines": ("stanford-bunny.obj", {"lines": {"silhouette": {"method": "backface_lines"}}}),
    "bunny back-face lines, wide, large offset": (
        "stanford-bunny.obj", {"lines": {"silhouette": {"method": "backface_lines", "width": 6.0},
                                         "offset": {"factor": 6.0, "units": 40.0}}}),
    "bunny back-face lines, wide angle, filling the frame": (
        "stanford-bunny.obj", {"camera": {"fov": 100.0, "margin": 1.0, "elevation": 50.0},
                               "lines": {"silhouette": {"method": "backface_lines"}}}),
    "fandisk hidden_line wireframe": ("fandisk.obj", {"preset": "hidden_line", "lines": WIREFRAME}),
    "fandisk technical": ("fandisk.obj", {"preset": "technical"}),
    "spot toon, orthographic": ("spot.obj", {"preset": "toon", "camera": {"projection": "orthographic"},
                                             "lines": WIREFRAME}),
    "spot back-face lines, no offset": ("spot.obj", {"lines": {"silhouette": {"method": "backface_lines"},
                                                              "offset": {"factor": 0.0, "units": 0.0}}}),
    "bunny wireframe, MSAA 4": ("stanford-bunny.obj", {"lines": WIREFRAME, "output": {"antialias": 4}}),
    "bunny back-face lines, MSAA 4": ("stanford-bunny.obj", {"lines": {"silhouette": {"method": "backface_lines"}},
                                                             "output": {"antialias": 4}}),
    "fandisk hidden_line wireframe, MSAA 2": ("fandisk.obj", {"preset": "hidden_line", "lines": WIREFRAME,
                                                              "output": {"antialias": 2}}),
}


@pytest.mark.parametrize("case", list(CASES))
def test_culled_frames_equal_frames_with_every_quad_drawn(
        renderer: Renderer, meshes_dir: Path, monkeypatch: pytest.MonkeyPatch, case: str) -> None:
    mesh, params = CASES[case]
    prepared = renderer.load((meshes_dir / mesh).read_bytes(), mesh)
    culled, whole = _both(renderer, prepared, params, monkeypatch)
    assert (whole[..., :3] < 128).any(axis=-1).sum() > 100  # lines were drawn
    np.testing.assert_array_equal(culled, whole)


def _quads(renderer: Renderer, prepared: Any, request: RenderRequest, monkeypatch: pytest.MonkeyPatch) -> int:
    """Triangles the visible-line pass emitted (two per quad)."""
    counted: list[int] = []
    draw = frame.draw_visible

    def counting(*args: Any) -> None:
        query = renderer.ctx.query(primitives=True)
        with query:
            draw(*args)
        counted.append(query.primitives)

    with monkeypatch.context() as m:
        m.setattr(frame, "draw_visible", counting)
        renderer.render(prepared, request)
    return counted[0]


def test_the_far_side_of_a_wireframe_is_not_drawn(
        renderer: Renderer, meshes_dir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """About half the bunny's edges face away and lie behind its front: their quads go."""
    # every edge as a quad: the two passes (at AA 1 the fill inks most edges, wire_edges.py)
    monkeypatch.setattr(frame, "folds_wireframe", lambda *args: False)
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    request = _request({"lines": {**WIREFRAME, "silhouette": {"enabled": False}, "crease": {"enabled": False},
                                  "boundary": {"enabled": False}}}, 512)
    culled = _quads(renderer, prepared, request, monkeypatch)
    with monkeypatch.context() as m:
        m.setattr(PassTarget, "occlusion_tiles", lambda self, edges: None)
        every = _quads(renderer, prepared, request, monkeypatch)
    assert every == 2 * len(prepared.features.edges)
    assert culled < 0.65 * every, (culled, every)
    msaa = _request({"lines": request.lines.model_dump(), "output": {"antialias": 4}}, 512)
    assert _quads(renderer, prepared, msaa, monkeypatch) < 0.65 * every


def test_x_ray_frames_and_small_passes_draw_every_quad(
        renderer: Renderer, meshes_dir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """No tiles where the surface writes no depth (``hidden.mode = show``) or the pass has
    fewer than MIN_EDGES edges (the tile pass would cost what it saves)."""
    monkeypatch.setattr(frame, "folds_wireframe", lambda *args: False)  # every edge a quad
    prepared = renderer.load((meshes_dir / "fandisk.obj").read_bytes(), "fandisk.obj")
    edges = len(prepared.features.edges)
    assert edges >= MIN_EDGES
    lines = {**WIREFRAME, "silhouette": {"enabled": False}, "crease": {"enabled": False},
             "boundary": {"enabled": False}}
    assert _quads(renderer, prepared, _request({"lines": {**lines, "hidden": {"mode": "show"}}}), monkeypatch) == 2 * edges
    assert _quads(renderer, prepared, _request({"lines": lines}), monkeypatch) < 2 * edges
    with monkeypatch.context() as m:
        m.setattr(target, "MIN_EDGES", edges + 1)
        assert _quads(renderer, prepared, _request({"lines": lines}), monkeypatch) == 2 * edges


def test_the_block_max_programs_reduce_the_blocks_their_passes_read() -> None:
    """One shader (depth_max.frag) makes both max-depth maps; its BLOCK must be the size the
    reading code assumes: occlusion.TILE for the tiles, back_faces.CELL for the grid."""
    from renderer.gl.shaders import PROGRAMS
    from renderer.raster.passes.back_faces import CELL
    for name, block in (("occlusion_tiles", TILE), ("depth_grid", CELL)):
        for suffix in ("", "_ms2", "_ms4"):
            assert ("BLOCK", str(block)) in PROGRAMS[name + suffix].defines

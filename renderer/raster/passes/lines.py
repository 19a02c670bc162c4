"""Edge lines as screen-space quads (lines.geom): any width, round caps, antialiased edges,
optional dashes; the one routine every edge-based line pass draws with. Passes testing
depth ``<=`` over the surface pass the frame's occlusion tiles, so quads the surface hides
are dropped before rasterisation (:mod:`renderer.raster.passes.occlusion`)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import moderngl

from renderer.gl.shaders import uniform, write_matrix
from renderer.gl.state import GLState
from renderer.plan import Ink, LinePlan
from renderer.raster.passes.occlusion import bind_occlusion
from renderer.raster.target import PassTarget
from renderer.style import RGBA
from renderer.types import Edges, Points

# How far a line quad reaches past the half width (lines.geom): the coverage ramp ends 1/2 px
# out, so 1/2 px holds every pixel centre with ink; under MSAA a pixel's samples spread ~1/2
# px round its centre, so the quad reaches 1 px to cover all of them.
FEATHER = 0.5
FEATHER_MSAA = 1.0

# Lines are pulled toward the viewer by this much NDC depth on top of the fill's polygon
# offset, so a wide quad spilling over the faces beside a crease is not cut by them.
DEPTH_BIAS = 2e-5


def line_state(depth_func: str = "<=", polygon_offset: tuple[float, float] = (0.0, 0.0)) -> GLState:
    """Lines blend over the frame, depth-tested, writing no depth."""
    return GLState(depth_func=depth_func, depth_write=False, blend=True, polygon_offset=polygon_offset)


@dataclass(frozen=True)
class LineStroke:
    width: float  # pixels of the framebuffer (already × supersampling)
    color: RGBA
    dash: float = 0.0  # dash length in pixels, 0 = solid
    shorten: float = 0.0  # pixels trimmed off both ends (halo depth pass)
    depth_bias: float = DEPTH_BIAS  # NDC depth toward the viewer
    push: float = 0.0  # view-space distance moved away from the eye along each eye ray
    push_px: float = 0.0  # at least this many pixels' width at the endpoint's depth (halo pass)
    hard: bool = False  # whole pixels, no antialiased fringe (the stencil wireframe's outlines)

    @staticmethod
    def of(ink: Ink, *, dash: float = 0.0) -> LineStroke:
        return LineStroke(width=ink.width, color=ink.rgba, dash=dash)


def set_line_uniforms(t: PassTarget, stroke: LineStroke, program_name: str = "lines",
                      tiles: moderngl.Texture | None = None) -> moderngl.Program:
    """The line program (``program_name``: ``lines`` or a variant on its stages) with
    ``stroke`` and the view set; returns it. ``tiles``: the frame's occlusion tiles, for a
    pass testing depth ``<`` or ``<=`` (the polygon offset in effect is read from the
    context); None: every quad is drawn."""
    program = t.programs[program_name]
    write_matrix(program, "u_view", t.view.view)
    write_matrix(program, "u_proj", t.view.proj)
    uniform(program, "u_orthographic").value = t.view.orthographic
    uniform(program, "u_push").value = stroke.push
    uniform(program, "u_push_px").value = stroke.push_px
    uniform(program, "u_pixel").value = 2.0 / (float(t.view.proj[1, 1]) * t.size[1])  # view units per pixel
    uniform(program, "u_viewport").value = (float(t.size[0]), float(t.size[1]))
    uniform(program, "u_width").value = stroke.width
    uniform(program, "u_feather").value = FEATHER_MSAA if t.samples else FEATHER
    uniform(program, "u_color").value = stroke.color
    uniform(program, "u_dash").value = stroke.dash
    uniform(program, "u_shorten").value = stroke.shorten
    uniform(program, "u_hard").value = stroke.hard
    uniform(program, "u_depth_bias").value = stroke.depth_bias
    bind_occlusion(program, tiles, t.ctx.polygon_offset)
    return program


def draw_edges(t: PassTarget, edges: Edges, stroke: LineStroke, *,
               cache_key: tuple[object, ...] | None = None, points: Points | None = None,
               program: str = "lines", tiles: moderngl.Texture | None = None) -> None:
    """Draw ``edges`` (k, 2) over the mesh in the GL state the caller set (:func:`line_state`).

    ``cache_key`` names an edge set that does not change with the view, so its GPU index
    buffer is kept with the mesh. ``points``: (n, 3) float32 positions the edges index
    (curves crossing faces); None: the mesh's vertices. ``program``: the line program.
    ``tiles``: the frame's occlusion tiles (:func:`set_line_uniforms`).
    """
    if len(edges) == 0:
        return
    prog = set_line_uniforms(t, stroke, program, tiles)
    if points is not None and cache_key is not None:
        t.gpu.cached_segment_vao(prog, cache_key, points, edges).render(moderngl.LINES)
        return
    if points is not None:
        vao, *buffers = t.gpu.segment_vao(prog, points, edges)
        vao.render(moderngl.LINES)
        vao.release()
        for buffer in buffers:
            buffer.release()
        return
    if cache_key is not None:
        t.gpu.cached_line_vao(prog, cache_key, edges).render(moderngl.LINES)
        return
    vao, index = t.gpu.line_vao(prog, edges)
    vao.render(moderngl.LINES)
    vao.release()
    index.release()


def draw_line(t: PassTarget, line: LinePlan, stroke: LineStroke, *, program: str = "lines",
              tiles: moderngl.Texture | None = None) -> None:
    """The edges of ``line`` in ``stroke``."""
    draw_edges(t, line.edges, stroke, cache_key=line.cache_key, points=line.points, program=program, tiles=tiles)


def draw_visible(t: PassTarget, lines: Sequence[LinePlan]) -> None:
    """The lecture's step 2: the lines that pass the depth test ``<=``, each in its ink.

    They blend and write no depth, so the program that never discards (``lines_blend``)
    lets llvmpipe reject hidden fragments before shading; quads the surface hides wholly
    are dropped by the occlusion tiles."""
    drawn = [line for line in lines if line.by_lines and line.stroke is None and len(line.edges)]
    if not drawn:  # styled strokes come from the vector drawing
        return
    tiles = t.occlusion_tiles(sum(len(line.edges) for line in drawn))
    with t.state(line_state("<=")):
        for line in drawn:
            draw_line(t, line, LineStroke.of(line.ink), program="lines_blend", tiles=tiles)

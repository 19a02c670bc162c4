"""The fill's back faces where they may show, after the front faces.

On llvmpipe a triangle costs its setup, binning and coverage whether or not its fragments
pass the depth test, and an open mesh's back faces are half its triangles, nearly all of
them hidden behind front faces. A closed surface seen from outside culls them
(``fill._back_faces_hidden``); any other surface is drawn here in two passes that give the
pixels one pass gives:

1. the front faces (``cull = back``), in face order, as the fill;
2. the max-depth grid of what they left: level 0 the farthest depth under each
   ``CELL`` x ``CELL`` pixels, every sample of them (``depth_max.frag``), each level above the farthest of 2 x 2
   below (``depth_grid_reduce.frag``);
3. the back faces (``cull = front``), in face order, through ``back_faces.geom``: a
   triangle whose nearest corner lies behind the farthest depth of the grid texels under
   its box (the coarsest level where it spans at most 2 x 2) is dropped before setup. Its
   fragments could not have passed the depth test: each lies within its corners' depths,
   pushed back further by the polygon offset (factor and units are never negative).

Every other back face is drawn with the same program, vertices and state as in one pass,
so each pixel gets the same nearest fragment; only two fragments of exactly equal depth,
one front and one back, may resolve the other way (the first drawn wins a tie, and the
front faces are now drawn first). Seen through the bunny's holes and along its outline
(grid cells there hold the background's depth) ~10 % of its back faces are drawn.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import moderngl
import numpy as np

from renderer.gl import raw
from renderer.gl.shaders import uniform
from renderer.gl.state import GLState, gl_state
from renderer.raster.target import PassTarget

CELL = 4  # pixels per level-0 texel, each way (the depth_grid programs, back_faces.geom)
GRID_UNIT = 5  # texture unit of the grid in the back-face pass (the fills use 0..1)
_GRID_CACHE = 2  # sizes kept per context


@dataclass(eq=False)
class DepthGrid:
    """The max-depth grid of one framebuffer size: an R32F square texture of a power of two
    texels with every mip level, and a framebuffer per level."""

    texture: moderngl.Texture
    levels: list[tuple[moderngl.Framebuffer, moderngl.Renderbuffer]]

    @property
    def top(self) -> int:
        return len(self.levels) - 1

    @staticmethod
    def make(ctx: moderngl.Context, size: tuple[int, int]) -> DepthGrid:
        side = 1 << max(0, int(np.ceil(np.log2(-(-max(size) // CELL)))))
        texture = ctx.texture((side, side), 1, dtype="f4")
        top = side.bit_length() - 1
        texture.build_mipmaps(0, top)
        texture.filter = (moderngl.NEAREST_MIPMAP_NEAREST, moderngl.NEAREST)
        levels = []
        for level in range(top + 1):
            # a framebuffer of the level's size whose color is then that level of the grid
            stand_in = ctx.renderbuffer((max(side >> level, 1),) * 2, 1, dtype="f4")
            fbo = ctx.framebuffer(color_attachments=[stand_in])
            raw.attach_texture(fbo.glo, raw.GL_COLOR_ATTACHMENT0, texture.glo, level)
            levels.append((fbo, stand_in))
        return DepthGrid(texture, levels)

    def release(self) -> None:
        """Release (the caller has bound another framebuffer)."""
        for fbo, stand_in in self.levels:
            fbo.release()
            stand_in.release()
        self.texture.release()


def build_grid(t: PassTarget) -> DepthGrid:
    """The max-depth grid of what ``t`` holds now; ``t.fbo`` is bound again after."""
    if t.depth is None:
        raise ValueError("the back-face test reads the target's depth")
    cache = t.cache.lru("depth_grid", _GRID_CACHE, DepthGrid.release)
    grid: DepthGrid = cache.get_or_make(t.size, lambda: DepthGrid.make(t.ctx, t.size))
    vao = t.cache.lru("depth_grid_vaos", 3, lambda v: v.release())
    flat = GLState(depth_test=False, depth_write=False)
    first = t.programs["depth_grid" + (f"_ms{t.samples}" if t.samples else "")]
    uniform(first, "u_depth").value = GRID_UNIT
    t.depth.use(location=GRID_UNIT)
    with gl_state(t.ctx, grid.levels[0][0], flat):
        _fullscreen(vao.get_or_make(first.glo, lambda: t.ctx.vertex_array(first, [])))
    reduce = t.programs["depth_grid_reduce"]
    uniform(reduce, "u_below").value = GRID_UNIT
    grid.texture.use(location=GRID_UNIT)
    for level in range(1, grid.top + 1):
        raw.texture_levels(grid.texture.glo, level - 1, level - 1)  # read the level below only
        with gl_state(t.ctx, grid.levels[level][0], flat):
            _fullscreen(vao.get_or_make("reduce", lambda: t.ctx.vertex_array(reduce, [])))
    raw.texture_levels(grid.texture.glo, 0, grid.top)
    t.fbo.use()
    return grid


def _fullscreen(vao: moderngl.VertexArray) -> None:
    """The fullscreen triangle of ``vao``: moderngl binds its program (drawing nothing), the
    draw goes through ctypes without the GIL. llvmpipe waits in it for the scenes that drew
    the depth it reads; the caller's other threads run meanwhile."""
    vao.render(moderngl.TRIANGLES, vertices=0)
    raw.draw_triangles(3)


def bind_back_face_test(t: PassTarget, program: moderngl.Program, grid: DepthGrid) -> None:
    """The grid and the frame size, for a ``fill_<mode>_backs`` program."""
    grid.texture.use(location=GRID_UNIT)
    uniform(program, "u_grid").value = GRID_UNIT
    uniform(program, "u_size").value = tuple(float(s) for s in t.size)
    uniform(program, "u_top").value = grid.top


def back_state(front: GLState) -> GLState:
    """The state of the back-face pass: the front pass's, culling the other side."""
    return replace(front, cull="front")

"""Occlusion tiles: line passes skip the quads the surface provably hides.

Most line quads of a dense mesh lie behind the surface (a wireframe's far side, the back-face
silhouette's edges just inside the outline), and llvmpipe pays for each quad's rasterisation
even when every fragment fails the depth test. After the surface is drawn, one small pass
reduces the frame's depth to the farthest depth of each ``TILE`` x ``TILE`` pixel tile;
the line geometry shader (``shaders/include/occlusion.glsl``) then drops a quad whose nearest
possible fragment (its corners' least depth, less the pass's polygon offset and rounding
slack) lies behind that over every tile its pixels can fall in. Such a quad fails a ``<`` or
``<=`` depth test at each of its pixels, so no pixel changes: the frame is byte-identical.

The map stays an upper bound for the rest of the frame: after the fill, passes on the
frame's depth write it only through ``<`` or ``<=`` tests (halo depth), which never raise a
stored depth, and nothing clears it. Multisampled frames take the farthest of every sample
of the tile's pixels. A pass drawing fewer than ``MIN_EDGES`` edges draws them all.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import moderngl

from renderer.gl import raw
from renderer.gl.pass_cache import PassCache
from renderer.gl.shaders import ProgramRegistry, uniform
from renderer.gl.state import GLState, gl_state

TILE = 8  # pixels per tile each way (OCCLUSION_TILE in occlusion.glsl)
# A pass of fewer edges draws every quad: the tile pass (0.6 ms single-sampled, 3 ms with 4
# samples at 1024^2 here) would cost about what culling their hidden half saves.
MIN_EDGES = 8192
_CACHE = 2  # tile-map sizes kept per context


def tile_grid(size: tuple[int, int]) -> tuple[int, int]:
    """Tiles covering a frame of ``size`` pixels."""
    return (-(-size[0] // TILE), -(-size[1] // TILE))


@dataclass(eq=False)
class _TileMap:
    texture: moderngl.Texture  # R32F, one texel per tile
    fbo: moderngl.Framebuffer

    @staticmethod
    def make(ctx: moderngl.Context, grid: tuple[int, int]) -> _TileMap:
        texture = ctx.texture(grid, 1, dtype="f4")
        texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        return _TileMap(texture, ctx.framebuffer(color_attachments=[texture]))

    def release(self) -> None:
        self.fbo.release()
        self.texture.release()


@dataclass(eq=False)
class OcclusionTiles:
    """The tile map of one frame's depth (``depth_texture``, ``size`` pixels), made on the
    first :meth:`texture` call, after the surface pass: call it outside any pass's state
    block (it binds its own framebuffer; the caller's next ``t.state`` binds the frame's)."""

    ctx: moderngl.Context
    programs: ProgramRegistry
    cache: PassCache
    depth_texture: int
    size: tuple[int, int]
    samples: int = 0  # MSAA samples of the depth texture (0: single-sampled)
    _made: moderngl.Texture | None = field(default=None, init=False)

    def texture(self) -> moderngl.Texture:
        if self._made is None:
            grid = tile_grid(self.size)
            maps = self.cache.lru("occlusion_tiles", _CACHE, _TileMap.release)
            tiles: _TileMap = maps.get_or_make(grid, lambda: _TileMap.make(self.ctx, grid))
            program = self.programs["occlusion_tiles" + (f"_ms{self.samples}" if self.samples else "")]
            uniform(program, "u_depth").value = 0
            raw.bind_texture(0, self.depth_texture, self.samples)
            with gl_state(self.ctx, tiles.fbo, GLState(depth_test=False, depth_write=False)):
                vao = self.ctx.vertex_array(program, [])
                vao.render(moderngl.TRIANGLES, vertices=3)
                vao.release()
            raw.bind_texture(0, 0, self.samples)  # the depth is the frame's attachment again, not sampled
            self._made = tiles.texture
        return self._made


def bind_occlusion(program: moderngl.Program, tiles: moderngl.Texture | None,
                   offset: tuple[float, float] = (0.0, 0.0), *, location: int = 0) -> None:
    """Set a line program's occlusion test: against ``tiles`` (texture unit ``location``)
    for a pass testing depth ``<`` or ``<=`` with polygon ``offset`` (factor, units); off
    when ``tiles`` is None."""
    uniform(program, "u_cull").value = tiles is not None
    if tiles is not None:
        tiles.use(location=location)
        uniform(program, "u_tiles").value = location
        uniform(program, "u_offset").value = offset

"""What a raster pass draws with and into: one type for every pass of a frame."""

from __future__ import annotations

from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import dataclass

import moderngl

from renderer.camera import View
from renderer.gl.buffers import GpuMesh
from renderer.gl.pass_cache import PassCache
from renderer.gl.shaders import ProgramRegistry
from renderer.gl.state import GLState, gl_state
from renderer.raster.passes.occlusion import MIN_EDGES, OcclusionTiles


@dataclass(frozen=True)
class PassTarget:
    """The context and its programs, the frame's framebuffer and its size, the mesh's buffers
    and the view of one frame. ``scale``: framebuffer pixels per output pixel (the plan's
    widths are already multiplied by it); ``samples``: MSAA samples of ``fbo`` (0: one per
    pixel). ``with_color``: the framebuffer with a texture as
    a second color attachment (:meth:`renderer.gl.targets.RenderTarget.with_color`); None
    where the target cannot take one (multisampled). ``occlusion``: the frame's occlusion
    tiles for the line passes (:mod:`renderer.raster.passes.occlusion`); None where the
    surface writes no depth. ``depth``: the framebuffer's depth as a texture (multisampled as
    it is) to read from once drawn, not while bound."""

    ctx: moderngl.Context
    programs: ProgramRegistry
    cache: PassCache  # GL objects kept between frames of this context
    fbo: moderngl.Framebuffer
    size: tuple[int, int]  # framebuffer pixels
    scale: int
    gpu: GpuMesh
    view: View
    samples: int = 0
    with_color: Callable[[moderngl.Texture], moderngl.Framebuffer] | None = None
    depth: moderngl.Texture | None = None  # the depth-stencil buffer, to sample
    occlusion: OcclusionTiles | None = None

    def occlusion_tiles(self, edges: int) -> moderngl.Texture | None:
        """The occlusion tile map (made on first use in the frame, after the surface) for a
        pass of ``edges`` line quads, or None (none, or too few edges to pay for it): call
        it before entering the line pass's state."""
        if self.occlusion is None or edges < MIN_EDGES:
            return None
        return self.occlusion.texture()

    def state(self, state: GLState) -> AbstractContextManager[None]:
        """``state`` on this target's framebuffer for a ``with`` block, the baseline after."""
        return gl_state(self.ctx, self.fbo, state)

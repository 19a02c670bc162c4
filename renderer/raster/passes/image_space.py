"""Image-space silhouettes and creases: discontinuities of rendered normal and depth buffers.

Beyond the lecture. Three steps, in buffers of the target's own framebuffer size:

1. G-buffer: the surface into an RGBA32F texture, ``xyz`` the view-space *face* normal
   (from screen derivatives of the position, so crease-split shading normals play no part)
   and ``w`` the view depth as a fraction of the bounding-sphere diameter; the clear value
   ``w = -1`` marks the background.
2. Cracks: between each pixel and its right and upper neighbours, a discontinuity is a
   depth jump over ``depth_threshold``, a normal turn over ``normal_threshold`` degrees, or
   object against background. One RG8 texel per pixel flags the two cracks.
3. Ink: each target pixel takes the distance to the nearest flagged crack (unit segments
   between pixels) within ``width / 2`` and blends ``color`` with a one-pixel ramp, so the
   line is centred on the discontinuity, ``width`` wide and antialiased.

Trade-off: sees only what is rendered (no hidden lines, no SVG), needs no mesh topology
(works on polygon soup), finds creases and occluding contours at once; a surface seen at a
grazing angle jumps in depth between pixels and can be taken for a contour.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import moderngl
import numpy as np

from api_schemas.lines import ImageSpace
from renderer.camera import screen_box
from renderer.gl.shaders import uniform, write_matrix
from renderer.gl.state import GLState, gl_state
from renderer.plan import SilhouettePass
from renderer.prepared import PreparedMesh
from renderer.raster.target import PassTarget

_BUFFER_CACHE = 2  # sizes kept per context
# The ink pass skips pixels whose neighbourhood has no crack, looked up in a mip level of the
# crack buffer (any crack leaves a nonzero mean: 255 / 4^L >= 4 up to level 3).
_SKIP_LEVELS = 3


@dataclass(eq=False)
class ImageBuffers:
    """G-buffer and crack buffer of one size."""

    gbuffer: moderngl.Texture  # RGBA16F: view-space face normal, depth fraction (-1 = none)
    depth: moderngl.Renderbuffer
    g_fbo: moderngl.Framebuffer
    cracks: moderngl.Texture  # RG8: crack to the right (r), crack above (g); mipmapped
    c_fbo: moderngl.Framebuffer

    @staticmethod
    def make(ctx: moderngl.Context, size: tuple[int, int]) -> ImageBuffers:
        gbuffer = ctx.texture(size, 4, dtype="f2")
        depth = ctx.depth_renderbuffer(size)
        cracks = ctx.texture(size, 2, dtype="f1")
        for texture in (gbuffer, cracks):
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        cracks.build_mipmaps(0, _SKIP_LEVELS)
        g_fbo = ctx.framebuffer(color_attachments=[gbuffer], depth_attachment=depth)
        c_fbo = ctx.framebuffer(color_attachments=[cracks])
        return ImageBuffers(gbuffer, depth, g_fbo, cracks, c_fbo)

    def release(self) -> None:
        """Release (the caller has bound another framebuffer)."""
        for obj in (self.g_fbo, self.c_fbo, self.gbuffer, self.depth, self.cracks):
            obj.release()


def _image_buffers(t: PassTarget) -> ImageBuffers:
    cache = t.cache.lru("image_space", _BUFFER_CACHE, ImageBuffers.release)
    image: ImageBuffers = cache.get_or_make(t.size, lambda: ImageBuffers.make(t.ctx, t.size))
    return image


def _fullscreen(ctx: moderngl.Context, program: moderngl.Program) -> None:
    """One viewport-covering triangle (fullscreen.vert makes its corners)."""
    vao = ctx.vertex_array(program, [])
    vao.render(moderngl.TRIANGLES, vertices=3)
    vao.release()


def draw_image_space(t: PassTarget, prepared: PreparedMesh, style: ImageSpace, sil: SilhouettePass) -> None:
    """Blend image-space edges of ``sil.ink`` into ``t.fbo`` (re-bound after)."""
    ctx, view = t.ctx, t.view
    programs = t.programs
    buffers = _image_buffers(t)  # made while t.fbo is bound: moderngl re-binds it
    center = (view.view @ np.append(prepared.center, 1.0))[2]
    diameter = 2.0 * max(prepared.radius, 1e-12)

    # 1. G-buffer.
    g = programs["image_space_gbuffer"]
    write_matrix(g, "u_mvp", view.mvp)
    write_matrix(g, "u_view", view.view)
    uniform(g, "u_depth_near").value = float(-center - diameter / 2)
    uniform(g, "u_depth_scale").value = float(1.0 / diameter)
    uniform(g, "u_orthographic").value = view.orthographic
    # Everything later passes read lies within the crack box plus two pixels.
    half = sil.ink.width / 2
    reach = int(math.ceil(half + 0.5))
    crack_box = screen_box(view, prepared.mesh.bounds, t.size, 2 * reach + 2)
    clear_box = screen_box(view, prepared.mesh.bounds, t.size, 2 * reach + 4)
    # moderngl keeps a scissor per framebuffer (ctx.scissor is the bound one's): each is set
    # after binding its framebuffer and reset to None after drawing.
    with gl_state(ctx, buffers.g_fbo, GLState(depth_func="<")):
        ctx.scissor = None
        buffers.g_fbo.clear(0.0, 0.0, 0.0, -1.0, depth=1.0, viewport=clear_box)
        t.gpu.surface_vao(g).render(moderngl.TRIANGLES)

    # 2. Cracks, within the mesh's screen box (the ink box plus the ink's reach: every crack
    # the ink reads is of this frame).
    c = programs["image_space_cracks"]
    uniform(c, "u_gbuffer").value = 0
    uniform(c, "u_depth_threshold").value = style.depth_threshold
    uniform(c, "u_cos_normal").value = math.cos(math.radians(style.normal_threshold))
    buffers.gbuffer.use(location=0)
    with gl_state(ctx, buffers.c_fbo, GLState(depth_test=False)):
        ctx.scissor = crack_box
        _fullscreen(ctx, c)
        ctx.scissor = None
    skip = max(0, math.ceil(math.log2(2 * reach + 1)))
    if skip <= _SKIP_LEVELS:
        buffers.cracks.build_mipmaps(0, skip)

    # 3. Ink into the target.
    ink = programs["image_space_ink"]
    uniform(ink, "u_cracks").value = 0
    uniform(ink, "u_half_width").value = half
    uniform(ink, "u_reach").value = reach
    uniform(ink, "u_skip_level").value = skip if skip <= _SKIP_LEVELS else -1
    uniform(ink, "u_color").value = sil.ink.rgba
    buffers.cracks.use(location=0)
    with t.state(GLState(depth_test=False, depth_write=False, blend=True)):
        ctx.scissor = screen_box(view, prepared.mesh.bounds, t.size, reach + 1)
        _fullscreen(ctx, ink)
        ctx.scissor = None

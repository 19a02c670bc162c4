"""Image-space silhouettes and creases: discontinuities of rendered normal and depth buffers.

Beyond the lecture. Three steps, in buffers of the target's own framebuffer size:

1. G-buffer: the surface into an RGBA16F texture, ``xyz`` the view-space *face* normal
   (from screen derivatives of the position, so crease-split shading normals play no part)
   and ``w`` the view depth as a fraction of the bounding-sphere diameter; the clear value
   ``w = -1`` marks the background.
2. Cracks: between each pixel and its right and upper neighbours, a discontinuity is a
   depth jump over ``depth_threshold``, a normal turn over ``normal_threshold`` degrees, or
   object against background. Two flags per pixel, packed 4 x 4 pixels to an R32UI word:
   one fragment per word (a sixteenth of the fragments, each G-buffer texel fetched
   25 / 16 times instead of 3; the cheap tests of all 32 pairs without branching, the
   extrapolated depth test only for the pairs a depth jump leaves open).
3. Ink: each target pixel takes the distance to the nearest flagged crack (unit segments
   between pixels) within ``width / 2`` and blends ``color`` with a one-pixel ramp, so the
   line is centred on the discontinuity, ``width`` wide and antialiased. Drawn as quads
   over the crack words that have a flag within reach of their pixels only (a point per
   2 x 2 words, ``image_space_ink.geom``): no fragment is made far from a line, and no
   mipmap of the flags is built to find them.

Steps 2 and 3 are scissored to the box of the mesh's projected vertices plus what each
reads around it (:func:`_mesh_box`).

Where the frame is single-sampled and the fill a flat, lambert, toon or gooch fill in a
uniform color that writes depth, step 1 is the fill's own second output (``fill_<mode>_gbuf``
into the target's color and depth plus the G-buffer texture, :func:`gbuffer_fill_target`):
the surface is rasterised once. The texel is the same (``shaders/include/gbuffer.glsl``);
the fill's polygon offset moves its depth test only, so the surfaces that win are the same
ones but for exact depth ties.

Trade-off: sees only what is rendered (no hidden lines, no SVG), needs no mesh topology
(works on polygon soup), finds creases and occluding contours at once; a surface seen at a
grazing angle jumps in depth between pixels and can be taken for a contour.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace

import moderngl
import numpy as np

from api_schemas.fill import FlatFill, GoochFill, LambertFill, ToonFill
from api_schemas.lines import ImageSpace
from renderer.gl.shaders import uniform, write_matrix
from renderer.gl.state import GLState, gl_state
from renderer.plan import SilhouettePass, SurfacePlan
from renderer.prepared import PreparedMesh
from renderer.raster.target import PassTarget

_BUFFER_CACHE = 2  # sizes kept per context
_BLOCK = 4  # pixels per crack word, each way (image_space_cracks.frag)
_GROUP = 2  # crack words per point of the ink pass, each way (image_space_ink.geom)
_GBUFFER_FILLS = (FlatFill, LambertFill, ToonFill, GoochFill)


@dataclass(eq=False)
class ImageBuffers:
    """G-buffer and crack buffer of one size."""

    gbuffer: moderngl.Texture  # RGBA16F: view-space face normal, depth fraction (-1 = none)
    depth: moderngl.Renderbuffer
    g_fbo: moderngl.Framebuffer
    cracks: moderngl.Texture  # R32UI, one texel per 4 x 4 pixels: 2 flags per pixel
    c_fbo: moderngl.Framebuffer

    @staticmethod
    def make(ctx: moderngl.Context, size: tuple[int, int]) -> ImageBuffers:
        gbuffer = ctx.texture(size, 4, dtype="f2")
        depth = ctx.depth_renderbuffer(size)
        cracks = ctx.texture(_blocks(size), 1, dtype="u4")
        for texture in (gbuffer, cracks):
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        g_fbo = ctx.framebuffer(color_attachments=[gbuffer], depth_attachment=depth)
        c_fbo = ctx.framebuffer(color_attachments=[cracks])
        return ImageBuffers(gbuffer, depth, g_fbo, cracks, c_fbo)

    def release(self) -> None:
        """Release (the caller has bound another framebuffer)."""
        for obj in (self.g_fbo, self.c_fbo, self.gbuffer, self.depth, self.cracks):
            obj.release()


def _blocks(size: tuple[int, int]) -> tuple[int, int]:
    """Crack words that cover ``size`` pixels."""
    return (-(-size[0] // _BLOCK), -(-size[1] // _BLOCK))


def _block_box(box: tuple[int, int, int, int] | None, block: int = _BLOCK) -> tuple[int, int, int, int] | None:
    """The blocks of ``block`` x ``block`` pixels holding the pixels of ``box`` (x, y, w, h),
    as (x, y, w, h) in blocks; None stays None."""
    if box is None:
        return None
    x, y, w, h = box
    x0, y0 = x // block, y // block
    return (x0, y0, -(-(x + w) // block) - x0, -(-(y + h) // block) - y0)


def _image_buffers(t: PassTarget) -> ImageBuffers:
    cache = t.cache.lru("image_space", _BUFFER_CACHE, ImageBuffers.release)
    image: ImageBuffers = cache.get_or_make(t.size, lambda: ImageBuffers.make(t.ctx, t.size))
    return image


def _fullscreen(ctx: moderngl.Context, program: moderngl.Program) -> None:
    """One viewport-covering triangle (fullscreen.vert makes its corners)."""
    vao = ctx.vertex_array(program, [])
    vao.render(moderngl.TRIANGLES, vertices=3)
    vao.release()


def gbuffer_in_fill(t: PassTarget, surface: SurfacePlan, sil: SilhouettePass | None) -> bool:
    """Whether the fill of ``surface`` writes the G-buffer of ``sil`` (step 1) itself."""
    return (sil is not None and isinstance(sil.style, ImageSpace) and t.with_color is not None
            and surface.method == "fill" and isinstance(surface.fill, _GBUFFER_FILLS)
            and not surface.asset and surface.writes_depth)


def _mesh_box(t: PassTarget, prepared: PreparedMesh, margin: int) -> tuple[int, int, int, int] | None:
    """Framebuffer rectangle (x, y, w, h), GL's lower-left origin, holding every pixel the
    mesh covers plus ``margin`` pixels; None (the whole frame) when a vertex lies behind the
    eye.

    The box of the projected vertices: with every vertex in front of the eye (w > 0) each
    triangle projects inside its corners' box, clipped parts included. Tighter than the
    projected bounding box (the bunny's 1024^2 frame: 46 % of the pixels instead of 76 %),
    which is what the full-screen passes below cost by; one (n, 3) projection per call.
    """
    v = prepared.mesh.vertices
    mvp = t.view.mvp
    w = v @ mvp[3, :3].astype(np.float32) + np.float32(mvp[3, 3])
    if len(v) == 0 or not (w > 1e-9).all():
        return None
    x = (v @ mvp[0, :3].astype(np.float32) + np.float32(mvp[0, 3])) / w
    y = (v @ mvp[1, :3].astype(np.float32) + np.float32(mvp[1, 3])) / w
    lo = (np.array([x.min(), y.min()], dtype=np.float64) * 0.5 + 0.5) * np.array(t.size)
    hi = (np.array([x.max(), y.max()], dtype=np.float64) * 0.5 + 0.5) * np.array(t.size)
    # float32 rounding is far below the one-pixel floor/ceil slack (margin >= 1)
    x0, y0 = np.maximum(np.floor(lo).astype(int) - margin, 0)
    x1, y1 = np.minimum(np.ceil(hi).astype(int) + margin, np.array(t.size))
    return (int(x0), int(y0), max(int(x1 - x0), 0), max(int(y1 - y0), 0))


def _reach(sil: SilhouettePass) -> int:
    return int(math.ceil(sil.ink.width / 2 + 0.5))


def _depth_range(prepared: PreparedMesh, t: PassTarget) -> tuple[float, float]:
    """(view depth of the bounding sphere's near side, 1 / diameter)."""
    center = (t.view.view @ np.append(prepared.center, 1.0))[2]
    diameter = 2.0 * max(prepared.radius, 1e-12)
    return float(-center - diameter / 2), float(1.0 / diameter)


def _clear_gbuffer(t: PassTarget, prepared: PreparedMesh, buffers: ImageBuffers, sil: SilhouettePass, *,
                   depth: bool) -> None:
    """The G-buffer's background (w = -1) over everything later passes read: the crack box
    plus two pixels. ``depth``: its depth buffer too (the separate G-buffer pass's; the
    fill's second output tests against the target's own, and clearing it too cost as much
    again)."""
    clear_box = _mesh_box(t, prepared, 2 * _reach(sil) + 4)
    # moderngl keeps a scissor per framebuffer (ctx.scissor is the bound one's): each is set
    # after binding its framebuffer and reset to None after drawing. glClear leaves what the
    # depth mask masks.
    with gl_state(t.ctx, buffers.g_fbo, GLState(depth_func="<", depth_write=depth)):
        t.ctx.scissor = None
        buffers.g_fbo.clear(0.0, 0.0, 0.0, -1.0, depth=1.0, viewport=clear_box)


def _gbuffer_uniforms(program: moderngl.Program, t: PassTarget, prepared: PreparedMesh, orthographic: str) -> None:
    near, scale = _depth_range(prepared, t)
    uniform(program, "u_depth_near").value = near
    uniform(program, "u_depth_scale").value = scale
    uniform(program, orthographic).value = t.view.orthographic


def bind_gbuffer_output(t: PassTarget, prepared: PreparedMesh, program: moderngl.Program) -> None:
    """The G-buffer uniforms of a ``fill_<mode>_gbuf`` program."""
    _gbuffer_uniforms(program, t, prepared, "u_gbuffer_orthographic")


@contextmanager
def gbuffer_fill_target(t: PassTarget, prepared: PreparedMesh, sil: SilhouettePass) -> Iterator[PassTarget]:
    """``t`` drawing into its color and depth plus the cleared G-buffer of its size (the
    fill's second output), for a ``with`` block; ``t.fbo`` is bound again after it."""
    if t.with_color is None:
        raise ValueError("this target takes no second color attachment")
    buffers = _image_buffers(t)  # made while t.fbo is bound: moderngl re-binds it
    _clear_gbuffer(t, prepared, buffers, sil, depth=False)
    both = t.with_color(buffers.gbuffer)
    try:
        yield replace(t, fbo=both)
    finally:
        t.fbo.use()
        both.release()


def draw_image_space(t: PassTarget, prepared: PreparedMesh, style: ImageSpace, sil: SilhouettePass, *,
                     gbuffer_drawn: bool = False) -> None:
    """Blend image-space edges of ``sil.ink`` into ``t.fbo`` (re-bound after).
    ``gbuffer_drawn``: the fill wrote this frame's G-buffer (:func:`gbuffer_fill_target`)."""
    ctx, view = t.ctx, t.view
    programs = t.programs
    buffers = _image_buffers(t)  # made while t.fbo is bound: moderngl re-binds it

    # 1. G-buffer.
    half = sil.ink.width / 2
    reach = _reach(sil)
    # Everything later passes read lies within the crack box plus two pixels.
    crack_box = _mesh_box(t, prepared, 2 * reach + 2)
    if not gbuffer_drawn:
        g = programs["image_space_gbuffer"]
        write_matrix(g, "u_mvp", view.mvp)
        write_matrix(g, "u_view", view.view)
        _gbuffer_uniforms(g, t, prepared, "u_orthographic")
        _clear_gbuffer(t, prepared, buffers, sil, depth=True)
        with gl_state(ctx, buffers.g_fbo, GLState(depth_func="<")):
            t.gpu.surface_vao(g).render(moderngl.TRIANGLES)

    # 2. Cracks, in the words over the mesh's screen box (the ink box plus the ink's reach:
    # every flag the ink measures is of this frame; the other flags of a word it reads only
    # keep a pixel from being dropped early).
    c = programs["image_space_cracks"]
    uniform(c, "u_gbuffer").value = 0
    uniform(c, "u_depth_threshold").value = style.depth_threshold
    uniform(c, "u_cos_normal").value = math.cos(math.radians(style.normal_threshold))
    buffers.gbuffer.use(location=0)
    with gl_state(ctx, buffers.c_fbo, GLState(depth_test=False)):
        ctx.scissor = _block_box(crack_box)
        _fullscreen(ctx, c)
        ctx.scissor = None

    # 3. Ink into the target.
    ink = programs["image_space_ink"]
    uniform(ink, "u_cracks").value = 0
    uniform(ink, "u_half_width").value = half
    uniform(ink, "u_reach").value = reach
    uniform(ink, "u_last").value = (t.size[0] - 1, t.size[1] - 1)
    uniform(ink, "u_color").value = sil.ink.rgba
    buffers.cracks.use(location=0)
    ink_box = _mesh_box(t, prepared, reach + 1)
    group = _BLOCK * _GROUP
    gx, gy, columns, rows = _block_box(ink_box or (0, 0, *t.size), group) or (0, 0, 0, 0)
    uniform(ink, "u_group0").value = (gx, gy)
    uniform(ink, "u_columns").value = max(columns, 1)
    uniform(ink, "u_span").value = -(-reach // _BLOCK)
    uniform(ink, "u_viewport").value = (float(t.size[0]), float(t.size[1]))
    with t.state(GLState(depth_test=False, depth_write=False, blend=True)):
        ctx.scissor = ink_box
        if columns * rows > 0:
            vao = ctx.vertex_array(ink, [])
            vao.render(moderngl.POINTS, vertices=columns * rows)
            vao.release()
        ctx.scissor = None

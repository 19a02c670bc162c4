"""GL pipeline state in one place: each pass states what it needs, the baseline comes back.

Every raster pass draws inside ``with gl_state(ctx, fbo, GLState(...)):``. On entry the
state is set whole (depth test and function, depth and color writes, blending, polygon
offset, culling, stencil test); on exit the :data:`BASELINE` is restored, so no pass
depends on what the one before it left, and no pass hand-restores anything.

moderngl applies a framebuffer's ``color_mask``/``depth_mask`` when the framebuffer is
next bound, so setting the masks re-binds ``fbo`` (same framebuffer, its full viewport).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Literal

import moderngl

from renderer.gl import raw

Cull = Literal["none", "front", "back"]


@dataclass(frozen=True)
class GLState:
    depth_test: bool = True
    depth_func: str = "<"
    depth_write: bool = True
    color_write: bool = True
    blend: bool = False  # "over" blending (see :func:`blend_over`) when on
    polygon_offset: tuple[float, float] = (0.0, 0.0)  # (factor, units)
    cull: Cull = "none"  # which winding is culled; counter-clockwise is front
    stencil_test: bool = False


BASELINE = GLState()


def blend_over(ctx: moderngl.Context) -> None:
    """RGB over, alpha accumulates: a transparent background ends up premultiplied."""
    # Separate alpha factors (glBlendFuncSeparate); moderngl's stub types only the pair form.
    ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA,  # type: ignore[assignment]
                      moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA)


def apply(ctx: moderngl.Context, fbo: moderngl.Framebuffer, state: GLState) -> None:
    """Set ``state`` whole, with ``fbo`` bound."""
    mask = (state.color_write,) * 4
    n = len(fbo.color_attachments)
    fbo.color_mask = mask if n <= 1 else (mask,) * n  # type: ignore[assignment]  # one per attachment
    fbo.depth_mask = state.depth_write
    fbo.use()
    (ctx.enable if state.depth_test else ctx.disable)(moderngl.DEPTH_TEST)
    ctx.depth_func = state.depth_func
    if state.blend:
        ctx.enable(moderngl.BLEND)
        blend_over(ctx)
    else:
        ctx.disable(moderngl.BLEND)
    ctx.polygon_offset = state.polygon_offset
    if state.cull == "none":
        ctx.disable(moderngl.CULL_FACE)
    else:
        ctx.enable(moderngl.CULL_FACE)
        ctx.front_face = "ccw"
        ctx.cull_face = state.cull
    raw.stencil_test(state.stencil_test)


@contextmanager
def gl_state(ctx: moderngl.Context, fbo: moderngl.Framebuffer, state: GLState) -> Iterator[None]:
    """``state`` for the block, :data:`BASELINE` after it (``fbo`` bound again)."""
    apply(ctx, fbo, state)
    try:
        yield
    finally:
        apply(ctx, fbo, BASELINE)

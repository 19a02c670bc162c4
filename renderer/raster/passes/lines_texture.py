"""Wireframe by 1D line texture: the ramp and its uniforms for the ``fill_*_wire`` programs.

The ramp maps the distance to the nearest triangle edge (pixels / reach) to line coverage:
1 on the line, a one-pixel antialiased edge at half the width, 0 beyond. Linear filtering.
"""

from __future__ import annotations

import moderngl
import numpy as np

from renderer.gl.shaders import uniform
from renderer.plan import Ink

_TEXELS = 128


def wire_ramp(ctx: moderngl.Context, width_px: float) -> tuple[moderngl.Texture, float]:
    """Ramp texture for a line of ``width_px``; returns it and its reach in pixels."""
    half = width_px / 2
    reach = half + 1.0
    distance = (np.arange(_TEXELS) + 0.5) / _TEXELS * reach
    # Each side of an edge belongs to one triangle, so a triangle draws half the line.
    coverage = np.clip(half + 0.5 - distance, 0.0, 1.0)
    tex = ctx.texture((_TEXELS, 1), 1, np.round(coverage * 255).astype(np.uint8).tobytes())
    tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
    tex.repeat_x = tex.repeat_y = False
    return tex, reach


def bind_wire_texture(ctx: moderngl.Context, program: moderngl.Program, wire: Ink) -> list[moderngl.Texture]:
    """Bind the ramp of ``wire`` (width in framebuffer pixels); returns it, to release after."""
    tex, reach = wire_ramp(ctx, wire.width)
    tex.use(location=2)
    uniform(program, "u_wire_ramp").value = 2
    uniform(program, "u_wire_color").value = wire.rgba
    uniform(program, "u_wire_reach").value = reach
    return [tex]

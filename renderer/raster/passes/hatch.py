"""Hatch fill uniforms: the resolved bands of a :class:`renderer.plan.HatchPlan` bound to the
``fill_hatch_screen`` or ``fill_hatch_object`` program (one pass, lines antialiased in the
fragment shader by their distance in pixels)."""

from __future__ import annotations

import moderngl
import numpy as np

from renderer.gl.shaders import uniform
from renderer.plan import HatchPlan

MAX_BANDS = 8  # u_band[8] in shaders/include/hatch.glsl


def hatch_program_name(hatch: HatchPlan) -> str:
    return "fill_hatch_object" if hatch.object else "fill_hatch_screen"


def band_table(hatch: HatchPlan) -> np.ndarray:
    """(8, 4) float32 rows (spacing in target pixels, cos angle, sin angle, crossed) per band,
    darkest first; rows past ``hatch.bands`` are zeros (blank)."""
    table = np.zeros((MAX_BANDS, 4), np.float32)
    n = hatch.bands
    table[:n, 0] = hatch.spacing
    table[:n, 1] = np.cos(hatch.angle)
    table[:n, 2] = np.sin(hatch.angle)
    table[:n, 3] = hatch.crossed
    return table


def bind_hatch(program: moderngl.Program, hatch: HatchPlan) -> None:
    uniform(program, "u_band").write(band_table(hatch).tobytes())
    uniform(program, "u_bands").value = hatch.bands
    uniform(program, "u_ink_width").value = hatch.ink.width
    uniform(program, "u_ink").value = hatch.ink.rgba
    uniform(program, "u_paper").value = hatch.paper
    if hatch.object:  # the screen program has no model position (the compiler drops it)
        uniform(program, "u_center").value = tuple(float(x) for x in hatch.center)
        uniform(program, "u_object_per_pixel").value = hatch.object_per_pixel

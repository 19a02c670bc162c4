"""Toon ramps: the tone texture (nearest = hard bands, linear = smoothed band edges) and the
one-tone specular ramp (always linear), bound to the toon program."""

from __future__ import annotations

import moderngl
import numpy as np

from api_schemas.fill import ToonFill
from renderer.gl.shaders import uniform
from renderer.style import rgba, tone_colors, tone_profile

# Texels per tone: with linear filtering a band edge blends over one texel, 1/16 of a band.
_TEXELS_PER_TONE = 16
_SPECULAR_TEXELS = 256


def tone_ramp(ctx: moderngl.Context, fill: ToonFill, *, profile: bool = False) -> moderngl.Texture:
    """The tones as a ramp; ``profile``: their brightness profile instead (for asset colors)."""
    colors = tone_profile(fill.tones) if profile else tone_colors(fill.tones)
    repeat = 1 if fill.ramp_filter == "nearest" else _TEXELS_PER_TONE
    texels = np.repeat(colors, repeat, axis=0)
    tex = ctx.texture((len(texels), 1), 4, np.ascontiguousarray(texels).tobytes())
    flt = moderngl.NEAREST if fill.ramp_filter == "nearest" else moderngl.LINEAR
    tex.filter = (flt, flt)
    tex.repeat_x = tex.repeat_y = False
    return tex


def specular_ramp(ctx: moderngl.Context, threshold: float) -> moderngl.Texture:
    s = (np.arange(_SPECULAR_TEXELS) + 0.5) / _SPECULAR_TEXELS
    texels = np.where(s >= threshold, 255, 0).astype(np.uint8)
    tex = ctx.texture((_SPECULAR_TEXELS, 1), 1, texels.tobytes())
    tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
    tex.repeat_x = tex.repeat_y = False
    return tex


def bind_toon(
    ctx: moderngl.Context, program: moderngl.Program, fill: ToonFill, orthographic: bool,
    *, profile: bool = False,
) -> list[moderngl.Texture]:
    """Bind both ramps to ``program``; returns the textures to release after drawing."""
    tones = tone_ramp(ctx, fill, profile=profile)
    spec = specular_ramp(ctx, fill.specular.threshold)
    tones.use(location=0)
    spec.use(location=1)
    uniform(program, "u_tones").value = 0
    uniform(program, "u_specular_ramp").value = 1
    uniform(program, "u_specular").value = fill.specular.enabled
    uniform(program, "u_specular_color").value = rgba(fill.specular.color)
    uniform(program, "u_orthographic").value = orthographic
    return [tones, spec]

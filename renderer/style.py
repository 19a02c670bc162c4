"""Plain values the passes read, derived from the request: colors and tone ramps."""

from __future__ import annotations

import numpy as np

from api_schemas.fill import GoochFill, ToneCount

RGBA = tuple[float, float, float, float]


def hex8(color: str) -> str:
    """``#rgb``, ``#rrggbb`` or ``#rrggbbaa`` -> ``rrggbbaa``, lower case (alpha ``ff`` if none)."""
    hexes = color.lstrip("#").lower()
    if len(hexes) == 3:
        hexes = "".join(c * 2 for c in hexes)
    return hexes + "ff" if len(hexes) == 6 else hexes


def rgba(color: str) -> RGBA:
    """``#rgb``, ``#rrggbb`` or ``#rrggbbaa`` -> (r, g, b, a) floats in [0, 1]."""
    hexes = hex8(color)
    r, g, b, a = (int(hexes[i : i + 2], 16) / 255.0 for i in range(0, 8, 2))
    return (r, g, b, a)


def background_rgba(background: str) -> RGBA:
    """Clear color; ``transparent`` clears to (0, 0, 0, 0) so blended RGB is premultiplied."""
    return (0.0, 0.0, 0.0, 0.0) if background == "transparent" else rgba(background)


def tone_colors(tones: list[str] | ToneCount) -> np.ndarray:
    """(k, 4) uint8 RGBA tone colors, dark to light."""
    if isinstance(tones, ToneCount):
        base = np.array(rgba(tones.color))
        k = np.linspace(tones.dark, 1.0, tones.count)[:, None]
        colors = np.hstack([base[None, :3] * k, np.full((tones.count, 1), base[3])])
    else:
        colors = np.array([rgba(c) for c in tones])
    return np.round(colors * 255).astype(np.uint8)


def gooch_tints(fill: GoochFill) -> tuple[np.ndarray, np.ndarray]:
    """(3,) float64 RGB of the cool and the warm end: ``cool + alpha·color``, ``warm + beta·color``."""
    color = np.array(rgba(fill.color)[:3])
    cool = np.clip(np.array(rgba(fill.cool)[:3]) + fill.alpha * color, 0, 1)
    warm = np.clip(np.array(rgba(fill.warm)[:3]) + fill.beta * color, 0, 1)
    return cool, warm


def tone_profile(tones: list[str] | ToneCount) -> np.ndarray:
    """(k, 4) uint8 gray brightness of each tone, dark to light, for an asset's colors.

    A count gives ``dark``..1 evenly (tone *k* is then ``asset color × b_k``); a list gives
    each color's luminance (Rec. 709 weights) relative to the lightest one's.
    """
    if isinstance(tones, ToneCount):
        b = np.linspace(tones.dark, 1.0, tones.count)
    else:
        rgb = np.array([rgba(c)[:3] for c in tones])
        luminance = rgb @ np.array([0.2126, 0.7152, 0.0722])
        b = luminance / max(float(luminance.max()), 1e-6)
    gray = np.round(np.clip(b, 0.0, 1.0) * 255).astype(np.uint8)
    return np.stack([gray, gray, gray, np.full_like(gray, 255)], axis=1)

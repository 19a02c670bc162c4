"""The surface under an SVG's lines: an embedded PNG of the fill pass, or its tone regions
traced as vector shapes.

Both come from the ordinary raster renderer drawing the fill alone
(:func:`renderer.plan.plan_fill_layer`: no lines, transparent background). For ``vector`` the fill is made piecewise constant first: toon with ``nearest``
bands as it is, flat as one region, lambert and gooch posterized into ``POSTER_BANDS`` toon
bands; it is rendered at ``VECTOR_SCALE`` × the output size without antialiasing, and each
pixel gets the index of its tone (exact colours, or the nearest where the linear specular
ramp blends).

Regions are *stacked*, not tiled: layer ``k`` fills every pixel whose tone index is ``>= k``
(nested sets), traced by marching squares (contourpy) on that binary mask and painted in
tone ``k``'s colour over layer ``k - 1``. Each band then shows where it should, and no hole
or sliver can open between two bands, since the lower layer runs on under the upper one.
"""

from __future__ import annotations

from dataclasses import dataclass

import contourpy
import numpy as np
import PIL.Image
from numpy.typing import NDArray

from api_schemas.fill import FlatFill, GoochFill, LambertFill, Specular, ToonFill
from renderer.style import gooch_tints, rgba, tone_colors
from renderer.types import Image
from renderer.vector.polylines import Polylines, simplify

VECTOR_SCALE = 2  # tone buffer pixels per output pixel
POSTER_BANDS = 8  # bands of a posterized lambert or gooch fill
MAX_COLORS_PER_MATERIAL = 16  # a textured or vertex-colored material is posterized to these
TRACE_TOLERANCE = 0.2  # output pixels: simplification of the traced outlines


@dataclass(frozen=True, eq=False)
class Region:
    """Pixels of tone ``>= k``: outer and hole rings (even-odd), output pixels."""

    color: tuple[int, int, int, int]  # RGBA 0..255
    rings: Polylines


def piecewise_constant(fill: FlatFill | LambertFill | ToonFill | GoochFill) -> FlatFill | ToonFill:
    """A fill of few exact colours that looks like ``fill``."""
    if isinstance(fill, FlatFill):
        return fill
    if isinstance(fill, ToonFill):
        return fill.model_copy(update={"ramp_filter": "nearest"})
    mid = (np.arange(POSTER_BANDS) + 0.5) / POSTER_BANDS  # diffuse term at each band's centre
    if isinstance(fill, LambertFill):
        base = np.array(rgba(fill.color))
        rgb = base[None, :3] * np.minimum(mid + fill.ambient, 1.0)[:, None]
        alpha = base[3]
    else:
        cool, warm = gooch_tints(fill)
        k = 0.5 * (1.0 + mid)[:, None]
        rgb = cool * (1 - k) + warm * k
        alpha = rgba(fill.color)[3]
    tones = [_hex(np.r_[c, alpha]) for c in rgb]
    return ToonFill(tones=tones, ramp_filter="nearest", specular=Specular(enabled=False),
                    source=fill.source, smoothing=fill.smoothing)


def _hex(c: NDArray[np.float64]) -> str:
    return "#" + "".join(f"{int(round(float(v) * 255)):02x}" for v in c)


def palette(fill: FlatFill | ToonFill) -> NDArray[np.uint8]:
    """(k, 4) uint8 RGBA colours of the tone indices 0..k-1 (the specular tone last)."""
    if isinstance(fill, FlatFill):
        return np.round(np.array([rgba(fill.color)]) * 255).astype(np.uint8)
    colors = tone_colors(fill.tones)
    if fill.specular.enabled:
        spec = np.round(np.array(rgba(fill.specular.color)) * 255).astype(np.uint8)
        spec[3] = colors[-1, 3]
        colors = np.vstack([colors, spec[None]])
    return colors


def tone_index(image: Image, colors: NDArray[np.uint8]) -> NDArray[np.int16]:
    """(h, w) int16: index into ``colors`` (k, 4) of each pixel, -1 where alpha is 0.

    Exact RGB matches by a sorted lookup; the rest (blends at the specular ramp, rounding
    of un-premultiplied alpha) by the nearest colour in RGB.
    """
    covered = image[..., 3] > 0
    key = _pack(image[..., :3])
    pal = _pack(colors[:, :3])
    order = np.argsort(pal, kind="stable")
    at = np.clip(np.searchsorted(pal[order], key), 0, len(pal) - 1)
    exact = pal[order][at] == key
    index = np.where(exact, order[at], -1).astype(np.int16)
    odd = covered & ~exact
    if odd.any():
        diff = image[odd][:, None, :3].astype(np.int32) - colors[None, :, :3].astype(np.int32)
        index[odd] = np.argmin((diff * diff).sum(axis=-1), axis=1)
    index[~covered] = -1
    return index


def material_color_index(image: Image, items: NDArray[np.uint32], face_material: NDArray[np.int32],
                         *, max_colors: int = MAX_COLORS_PER_MATERIAL) -> tuple[NDArray[np.int16], NDArray[np.uint8]]:
    """Index image and palette of an asset-colored fill: per material, its exact colors, or
    at most ``max_colors`` of them (median cut, Pillow) when it has more (textures, vertex
    colors).

    Parameters
    ----------
    image : (h, w, 4) uint8 the piecewise-constant fill in the asset's colors.
    items : (h, w) uint32 face id + 1 per pixel (0 = background), same size.
    face_material : (f,) int32 material of each face (-1 = none).

    Returns
    -------
    (h, w) int16 palette index (-1 where nothing is drawn), (k, 4) uint8 RGBA palette.
    """
    covered = (image[..., 3] > 0) & (items > 0)
    material = np.where(covered, face_material[np.maximum(items.astype(np.int64) - 1, 0)], -2)
    index = np.full(image.shape[:2], -1, dtype=np.int16)
    colors: list[NDArray[np.uint8]] = []
    count = 0
    for m in np.unique(material[covered]):  # one pass per material present, not per face
        sel = material == m
        rgb = image[sel][:, :3]
        packed = _pack(rgb)
        unique, inverse = np.unique(packed, return_inverse=True)
        if len(unique) > max_colors:
            strip = PIL.Image.fromarray(np.ascontiguousarray(rgb[None, :, :]), "RGB")
            quantized = strip.quantize(colors=max_colors, method=PIL.Image.Quantize.MEDIANCUT)
            inverse = np.asarray(quantized, dtype=np.int64)[0]
            palette_rgb = quantized.getpalette() or []  # a quantized image always has one
            used = np.asarray(palette_rgb[: 3 * max_colors], np.uint8).reshape(-1, 3)
            table = used[: int(inverse.max()) + 1]
        else:
            table = np.stack([(unique >> 16) & 255, (unique >> 8) & 255, unique & 255], axis=1).astype(np.uint8)
        index[sel] = count + inverse
        colors.append(np.hstack([table, np.full((len(table), 1), 255, np.uint8)]))
        count += len(table)
    palette_ = np.vstack(colors) if colors else np.zeros((0, 4), np.uint8)
    return index, palette_


def _pack(rgb: NDArray[np.uint8]) -> NDArray[np.int64]:
    rgb = rgb.astype(np.int64)
    packed: NDArray[np.int64] = (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]
    return packed


def tone_regions(index: NDArray[np.int16], colors: NDArray[np.uint8], scale: int) -> list[Region]:
    """Stacked regions ``index >= k`` for each tone present, bottom first, in output pixels."""
    present = np.unique(index[index >= 0])
    regions = []
    for i, k in enumerate(present):  # at most 17 tones: one trace per tone
        mask = index >= (k if i else 0)
        rings = trace(mask, scale)
        if len(rings):
            color = colors[k]
            regions.append(Region((int(color[0]), int(color[1]), int(color[2]), int(color[3])), rings))
    return regions


def trace(mask: NDArray[np.bool_], scale: int) -> Polylines:
    """Closed outlines of ``mask`` (h, w) at the 0.5 level between pixel centres, in output
    pixels (``scale`` mask pixels each), simplified within ``TRACE_TOLERANCE``."""
    padded = np.pad(mask, 1).astype(np.float64)  # a border of zeros closes every ring
    gen = contourpy.contour_generator(z=padded, line_type="ChunkCombinedOffset", name="serial")
    points, offsets = gen.lines(0.5)  # type: ignore[misc]
    if points[0] is None:
        return Polylines.empty()
    xy = (np.asarray(points[0], np.float64) - 1.0 + 0.5) / scale  # padded index -> pixels
    offs = np.asarray(offsets[0], np.int64)
    rings = Polylines(np.hstack([xy, np.zeros((len(xy), 1))]), offs, np.ones(len(offs) - 1, bool))
    return simplify(rings, TRACE_TOLERANCE)

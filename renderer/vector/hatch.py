"""Vector hatching: true lines clipped to the visible tone bands of a hatch fill.

The bands come from the ordinary raster renderer: the fill drawn as a toon fill of one
exact colour per band at ``HATCH_SCALE`` × the output size (:func:`band_fill`), read back
as a band index per pixel (:func:`band_index`). Visible occluding contours
(silhouettes, boundaries) are burnt into that image as "no band" (:func:`cut_along`), so a
band that runs on behind an ear is two regions, and no hatch line crosses a silhouette.
Each band is traced into closed rings (contourpy's marching squares), specks smaller than
half a hatch cell dropped, and every parallel line of a band and direction clipped to its
rings at once by scanline (:func:`clip_lines`, even-odd, exact for the rings; the tests
check it against shapely's point-in-polygon and intersection). An earlier version clipped
with shapely (GEOS overlay of all lines with the band's multipolygon); it drew the same
lines at about 20 times the cost, most of the hatched SVG's time.

Lines are the integers of g = (-x sin a + (H - y) cos a) / s over output pixels (x right,
y down, H the height): the same lines the screen-space PNG pass draws. Output depends only
on the inputs: lines in band, direction, line and along-line order.
"""

from __future__ import annotations

import contourpy
import numpy as np
from numpy.typing import NDArray

from api_schemas.fill import HatchFill, Specular, ToonFill
from renderer.camera import View
from renderer.plan import HatchPlan
from renderer.prepared import PreparedMesh
from renderer.silhouettes import silhouette_edges
from renderer.types import Image
from renderer.vector.polylines import Polylines, run_segments
from renderer.vector.visibility import Screen, all_visible, edge_faces_of, edge_runs

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]

HATCH_SCALE = 1  # band image pixels per output pixel: edges within half a pixel
OFF_SURFACE = "#ffffff"  # the band image's clear: red 255, no band's (bands are 0..7)
MIN_AREA = 0.5  # of a spacing²: rings smaller than this are dropped (specks)
MIN_LENGTH = 0.5  # output pixels: shorter clipped pieces are dropped


def band_fill(fill: HatchFill) -> ToonFill:
    """A toon fill whose tone k is exactly (k, k, k): band k (0 = darkest) by its red."""
    tones = [f"#{k:02x}{k:02x}{k:02x}" for k in range(fill.bands)]
    return ToonFill(tones=tones, ramp_filter="nearest", specular=Specular(enabled=False))


def band_index(image: Image) -> NDArray[np.int16]:
    """(h, w) int16 band of each pixel of a :func:`band_fill` render (unantialiased, cleared
    to ``OFF_SURFACE``); -1 off the surface."""
    red = image[..., 0].astype(np.int16)
    index: NDArray[np.int16] = np.where(red == 255, np.int16(-1), red)
    return index


def cut_along(index: NDArray[np.int16], segments: Floats, scale: int) -> NDArray[np.int16]:
    """``index`` (h, w) with the pixels under ``segments`` (s, 2, 2) output-pixel (x, y)
    set to -1, widened by one pixel: a gap 3 pixels wide."""
    out = index.copy()
    if len(segments) == 0:
        return out
    a, b = segments[:, 0] * scale, segments[:, 1] * scale
    n = np.maximum(np.ceil(np.hypot(*(b - a).T) * 2).astype(np.int64), 1) + 1  # half-pixel steps
    seg = np.repeat(np.arange(len(a)), n)
    t = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n - 1, n)
    p = a[seg] + (b - a)[seg] * t[:, None]
    h, w = index.shape
    for dx, dy in ((0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)):
        x = np.floor(p[:, 0]).astype(np.int64) + dx
        y = np.floor(p[:, 1]).astype(np.int64) + dy
        ok = (x >= 0) & (x < w) & (y >= 0) & (y < h)
        out[y[ok], x[ok]] = -1
    return out


def band_regions(index: NDArray[np.int16], bands: int, scale: int,
                 blank: frozenset[int] = frozenset()) -> list[Polylines]:
    """Per band (0 = darkest) the outlines of its pixels, traced at the 0.5 level between
    pixel centres (marching squares on the band's mask), in output pixels: closed rings,
    outer and hole alike (inside = inside an odd number of them). Bands in ``blank`` (no
    lines: spacing 0) are not traced: no rings."""
    out = []
    for k in range(bands):  # at most 8
        mask = index == k if k not in blank else np.zeros((0, 0), bool)
        rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
        if len(rows) == 0:
            out.append(Polylines.empty())
            continue
        # the band's bounding box, padded by one empty pixel so every ring closes
        y0, x0 = rows[0], cols[0]
        z = np.pad(mask[y0:rows[-1] + 1, x0:cols[-1] + 1], 1).astype(np.float64)
        gen = contourpy.contour_generator(z=z, line_type="ChunkCombinedOffset", name="serial")
        points, offsets = gen.lines(0.5)  # type: ignore[misc]
        xy = (np.asarray(points[0], np.float64) + [x0 - 0.5, y0 - 0.5]) / scale
        offs = np.asarray(offsets[0], np.int64)
        out.append(Polylines(np.hstack([xy, np.zeros((len(xy), 1))]), offs, np.ones(len(offs) - 1, bool)))
    return out


def ring_areas(rings: Polylines) -> Floats:
    """(r,) float64 unsigned area of each closed ring (shoelace)."""
    xy = rings.points[:, :2]
    nxt = np.roll(xy, -1, axis=0)
    cross = xy[:, 0] * nxt[:, 1] - nxt[:, 0] * xy[:, 1]
    last = rings.offsets[1:] - 1
    cross[last] = 0.0  # a ring repeats its first point last: no wrap-around term
    areas: Floats = np.abs(np.add.reduceat(cross, rings.offsets[:-1])) / 2 if len(rings) else np.zeros(0)
    return areas


def hatch_lines(regions: list[Polylines], plan: HatchPlan, height: float) -> tuple[Polylines, Ints]:
    """Hatch lines of each band clipped to its rings, and the band of each line.

    ``plan``: spacing and width in output pixels (the vector plan, scale 1). Rings smaller
    than ``MIN_AREA`` × spacing² are dropped first (specks; a speck's holes are smaller still).
    """
    parts: list[Floats] = []
    band_of: list[Ints] = []
    for k, rings in enumerate(regions):  # bands x directions: at most 16 clips
        s = float(plan.spacing[k])
        if s <= 0 or len(rings) == 0:
            continue
        rings = rings.take(np.flatnonzero(ring_areas(rings) >= MIN_AREA * s * s))
        angles = [plan.angle[k]] + ([plan.angle[k] + np.pi / 2] if plan.crossed[k] else [])
        for a in angles:
            seg = clip_lines(rings, float(a), s, height)
            seg = seg[np.hypot(*(seg[:, 1] - seg[:, 0]).T) >= MIN_LENGTH]
            parts.append(seg)
            band_of.append(np.full(len(seg), k, np.int64))
    if not parts:
        return Polylines.empty(), np.zeros(0, np.int64)
    seg = np.concatenate(parts)
    points = np.hstack([seg.reshape(-1, 2), np.zeros((2 * len(seg), 1))])
    offsets = np.arange(0, 2 * len(seg) + 1, 2, dtype=np.int64)
    return Polylines(points, offsets, np.zeros(len(seg), bool)), np.concatenate(band_of)


def clip_lines(rings: Polylines, angle: float, spacing: float, height: float) -> Floats:
    """(n, 2, 2) segments: the lines g = m (integers m), g = (-x sin a + (H - y) cos a) / s,
    where they run inside ``rings`` (even-odd), ordered by line, then along it.

    Scanline clipping: in the frame (u along the lines, v = g across them) every ring edge
    crosses the lines m with min(v0, v1) <= m < max(v0, v1) (half open, so a vertex on a
    line is counted once); a closed ring crosses each line an even number of times, so
    the crossings of one line sorted by u pair up into inside runs (1st-2nd, 3rd-4th, ...).
    """
    if len(rings) == 0:
        return np.zeros((0, 2, 2))
    normal = np.array([-np.sin(angle), -np.cos(angle)])  # unit; g s = p . normal + H cos a
    along = np.array([np.cos(angle), -np.sin(angle)])
    offset = height * np.cos(angle)
    xy = rings.points[:, :2]
    v = (xy @ normal + offset) / spacing
    u = xy @ along
    # edges i -> i + 1 within each ring (rings repeat their first point last)
    start = np.ones(len(xy), bool)
    start[rings.offsets[1:] - 1] = False
    i = np.flatnonzero(start)
    v0, v1, u0, u1 = v[i], v[i + 1], u[i], u[i + 1]
    lo, hi = np.ceil(np.minimum(v0, v1)), np.ceil(np.maximum(v0, v1))
    count = (hi - lo).astype(np.int64)
    edge = np.repeat(np.arange(len(i)), count)
    m = lo[edge] + (np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count))
    t = (m - v0[edge]) / (v1[edge] - v0[edge])  # count > 0: v0 != v1
    cross_u = u0[edge] + t * (u1[edge] - u0[edge])
    order = np.lexsort((cross_u, m))
    m, cross_u = m[order], cross_u[order]
    m_pair, u_pair = m.reshape(-1, 2), cross_u.reshape(-1, 2)
    foot = (m_pair[:, 0] * spacing - offset)[:, None] * normal[None, :]
    seg: Floats = foot[:, None, :] + u_pair[:, :, None] * along[None, None, :]
    return seg


def contour_segments(prepared: PreparedMesh, view: View, items: NDArray[np.uint32] | None, scale: int,
                     drawn: dict[str, Polylines]) -> Floats:
    """(s, 2, 2) output-pixel (x, y) ends of the visible pieces of the occluding contours:
    object-space silhouette and boundary edges, whether or not the request draws them.

    ``drawn``: the drawing's own visible ``silhouette``/``boundary`` polylines where it has
    them (their segments are taken as they are); the kinds it lacks are found here against
    ``items``, the item buffer at ``scale`` × the size (None when nothing is hidden).
    """
    features = prepared.features
    have = [polyline_segments(drawn[k]) for k in ("silhouette", "boundary") if k in drawn]
    missing = []
    if "silhouette" not in drawn:
        missing.append(silhouette_edges(features, prepared.centroids, view, prepared.manifold))
    if "boundary" not in drawn:
        missing.append(features.boundary_edges)
    if missing:
        edges = np.vstack(missing).astype(np.int32)
        screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, view)
        if items is None:
            runs = all_visible(screen, edges)
        else:
            runs = edge_runs(screen, edges, edge_faces_of(edges, features.edges, features.edge_faces), items, scale)
        seg, nodes = run_segments(runs.select(True), edges, screen.points)
        have.append(nodes[seg][:, :, :2])
    ends: Floats = np.concatenate(have) if have else np.zeros((0, 2, 2))
    return ends


def polyline_segments(lines: Polylines) -> Floats:
    """(s, 2, 2) consecutive point pairs of every polyline, (x, y)."""
    inner = np.ones(len(lines.points), bool)
    inner[lines.offsets[1:] - 1] = False
    i = np.flatnonzero(inner)
    seg: Floats = np.stack([lines.points[i, :2], lines.points[i + 1, :2]], axis=1)
    return seg

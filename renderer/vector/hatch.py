"""Vector hatching: true lines clipped to the visible tone bands of a hatch fill.

The bands come from the ordinary raster renderer: the fill drawn as a toon fill of one
exact colour per band at ``HATCH_SCALE`` × the output size (:func:`band_fill`), read back
as a band index per pixel (:func:`band_index`). Visible occluding contours
(silhouettes, boundaries) are burnt into that image as "no band" (:func:`cut_along`), so a
band that runs on behind an ear is two regions, and no hatch line crosses a silhouette.
Each band is traced into closed rings by marching squares, all bands in one vectorised
pass over the cells where bands meet (:func:`band_boundaries`: the directed edges and
rings contourpy's serial tracer draws, checked against it in the tests, at a quarter of
its time; the rings are kept as edges, which is all the clip needs), specks smaller than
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

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]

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


# Marching squares at the level 0.5 on a band's mask, per cell of four pixel centres
# (corners top-left, top-right, bottom-right, bottom-left: bits 0..3 of the cell's case):
# the outline's pieces join midpoints of the cell's edges (0 top, 1 right, 2 bottom,
# 3 left), each directed with the band on its left in x right, y down (cross > 0), and a
# saddle's two band corners kept apart: the segments contourpy's serial tracer draws.
_CASE_SEGMENTS = ((), ((0, 3),), ((1, 0),), ((1, 3),), ((2, 1),), ((0, 3), (2, 1)), ((2, 0),), ((2, 3),),
                  ((3, 2),), ((0, 2),), ((1, 0), (3, 2)), ((1, 2),), ((3, 1),), ((0, 1),), ((3, 0),), ())
_EDGE_X = (0.5, 1.0, 0.5, 0.0)  # each edge's midpoint in its cell, pixels from the top-left corner
_EDGE_Y = (0.0, 0.5, 1.0, 0.5)


@dataclass(frozen=True, eq=False)
class Boundary:
    """Closed rings as directed edges, output pixels: inside = inside an odd number of rings.

    Attributes
    ----------
    start, end : (e, 2) float64
        Each edge's ends (x right, y down); a ring's edges follow one another.
    ring : (e,) int64
        The ring of each edge, ``0 .. rings - 1``.
    """

    start: Floats
    end: Floats
    ring: Ints
    rings: int

    @staticmethod
    def of_rings(rings: Polylines) -> Boundary:
        """The edges of closed ``rings`` (each repeating its first point last)."""
        inner = np.ones(len(rings.points), bool)
        inner[rings.offsets[1:] - 1] = False
        i = np.flatnonzero(inner)
        return Boundary(rings.points[i, :2], rings.points[i + 1, :2], rings.owner()[i], len(rings))

    def areas(self) -> Floats:
        """(rings,) float64 unsigned area of each ring (shoelace over its edges)."""
        cross = self.start[:, 0] * self.end[:, 1] - self.end[:, 0] * self.start[:, 1]
        areas: Floats = np.abs(np.bincount(self.ring, weights=cross, minlength=self.rings)) / 2
        return areas

    def keep(self, rings: NDArray[np.bool_]) -> Boundary:
        """The edges of the rings where ``rings`` (rings,) is true (ring ids unchanged)."""
        e = rings[self.ring]
        return Boundary(self.start[e], self.end[e], self.ring[e], self.rings)


def band_boundaries(index: NDArray[np.int16], bands: int, scale: int,
                    blank: frozenset[int] = frozenset()) -> list[Boundary]:
    """Per band (0 = darkest) the outlines of its pixels, traced at the 0.5 level between
    pixel centres (marching squares on the band's mask, all bands at once), in output
    pixels: closed rings, outer and hole alike. Bands in ``blank`` (no lines: spacing 0)
    are not traced.

    Only the cells whose four pixels are not all of one band are looked at. Ring ids: the
    edge leaving each edge's end is the one that starts there (one per midpoint), so the
    rings are the cycles of that successor map (connected components).
    """
    padded = np.pad(index, 1, constant_values=-1)  # every ring closes inside the frame
    rows, cols = padded.shape
    tl, tr, br, bl = padded[:-1, :-1], padded[:-1, 1:], padded[1:, 1:], padded[1:, :-1]
    r, c = np.nonzero((tl != tr) | (tl != br) | (tl != bl))
    corners = np.stack([tl[r, c], tr[r, c], br[r, c], bl[r, c]], axis=1)  # (n, 4)
    count = np.array([len(s) for s in _CASE_SEGMENTS])
    edge_from = np.array([[s[i][0] if i < len(s) else 0 for i in range(2)] for s in _CASE_SEGMENTS])
    edge_to = np.array([[s[i][1] if i < len(s) else 0 for i in range(2)] for s in _CASE_SEGMENTS])
    ex, ey = np.array(_EDGE_X), np.array(_EDGE_Y)
    # midpoint ids: horizontal grid edges (top, bottom of a cell) r * cols + c, vertical
    # ones (left, right) rows * cols + r * cols + c, each at its own grid row and column
    base = np.array([0, rows * cols, 0, rows * cols])
    dr, dc = np.array([0, 0, 1, 0]), np.array([0, 1, 0, 0])
    out = []
    for k in range(bands):  # at most 8
        if k in blank:
            out.append(Boundary(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0, np.int64), 0))
            continue
        case = (corners == k) @ np.array([1, 2, 4, 8])
        n = count[case]
        cell = np.repeat(np.arange(len(case)), n)
        which = np.arange(len(cell)) - np.repeat(np.cumsum(n) - n, n)  # 1st or 2nd segment of its cell
        a, b = edge_from[case[cell], which], edge_to[case[cell], which]
        cr, cc = r[cell], c[cell]
        # padded pixel (row, col) has its centre at output (col - 0.5, row - 0.5) x scale
        start = np.stack([(cc + ex[a] - 0.5) / scale, (cr + ey[a] - 0.5) / scale], axis=1)
        end = np.stack([(cc + ex[b] - 0.5) / scale, (cr + ey[b] - 0.5) / scale], axis=1)
        src = base[a] + (cr + dr[a]) * cols + cc + dc[a]
        dst = base[b] + (cr + dr[b]) * cols + cc + dc[b]
        order = np.argsort(src, kind="stable")
        succ = order[np.searchsorted(src[order], dst)]  # the edge starting where each ends
        m = len(src)
        graph = coo_matrix((np.ones(m), (np.arange(m), succ)), shape=(m, m))
        rings, ring = connected_components(graph, directed=True, connection="weak") if m else (0, np.zeros(0))
        out.append(Boundary(start, end, ring.astype(np.int64), int(rings)))
    return out


def hatch_lines(regions: list[Boundary], plan: HatchPlan, height: float) -> tuple[Polylines, Ints]:
    """Hatch lines of each band clipped to its rings, and the band of each line.

    ``plan``: spacing and width in output pixels (the vector plan, scale 1). Rings smaller
    than ``MIN_AREA`` × spacing² are dropped first (specks; a speck's holes are smaller still).
    """
    parts: list[Floats] = []
    band_of: list[Ints] = []
    for k, rings in enumerate(regions):  # bands x directions: at most 16 clips
        s = float(plan.spacing[k])
        if s <= 0 or rings.rings == 0:
            continue
        rings = rings.keep(rings.areas() >= MIN_AREA * s * s)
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


def clip_lines(rings: Boundary, angle: float, spacing: float, height: float) -> Floats:
    """(n, 2, 2) segments: the lines g = m (integers m), g = (-x sin a + (H - y) cos a) / s,
    where they run inside ``rings`` (even-odd), ordered by line, then along it.

    Scanline clipping: in the frame (u along the lines, v = g across them) every ring edge
    crosses the lines m with min(v0, v1) <= m < max(v0, v1) (half open, so a vertex on a
    line is counted once); a closed ring crosses each line an even number of times, so
    the crossings of one line sorted by u pair up into inside runs (1st-2nd, 3rd-4th, ...).
    """
    if len(rings.ring) == 0:
        return np.zeros((0, 2, 2))
    normal = np.array([-np.sin(angle), -np.cos(angle)])  # unit; g s = p . normal + H cos a
    along = np.array([np.cos(angle), -np.sin(angle)])
    offset = height * np.cos(angle)
    p0, p1 = rings.start, rings.end
    v0 = (p0[:, 0] * normal[0] + p0[:, 1] * normal[1] + offset) / spacing
    v1 = (p1[:, 0] * normal[0] + p1[:, 1] * normal[1] + offset) / spacing
    u0 = p0[:, 0] * along[0] + p0[:, 1] * along[1]
    u1 = p1[:, 0] * along[0] + p1[:, 1] * along[1]
    lo, hi = np.ceil(np.minimum(v0, v1)), np.ceil(np.maximum(v0, v1))
    count = (hi - lo).astype(np.int64)
    edge = np.repeat(np.arange(len(v0)), count)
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

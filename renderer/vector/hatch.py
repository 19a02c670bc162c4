"""Vector hatching: true lines clipped to the visible tone bands of a hatch fill.

The bands come from the ordinary raster renderer: the fill drawn as a toon fill of one
exact colour per band at ``HATCH_SCALE`` × the output size (:func:`band_fill`), read back
as a band index per pixel (:func:`band_index`). Visible occluding contours
(silhouettes, boundaries) are burnt into that image as "no band" (:func:`cut_along`), so a
band that runs on behind an ear is two regions, and no hatch line crosses a silhouette.
Each band is traced into polygons with holes (contourpy's filled contours, one pass for
all of them), crumbs smaller than a hatch cell dropped, and cut with shapely
(GEOS): one intersection per band and direction of every parallel line at once.

Lines are the integers of g = (-x sin a + (H - y) cos a) / s over output pixels (x right,
y down, H the height): the same lines the screen-space PNG pass draws. Output depends only
on the inputs: lines in band, direction, line and along-line order.
"""

from __future__ import annotations

import contourpy
import numpy as np
import shapely  # type: ignore[import-untyped]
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
MIN_AREA = 0.5  # of a spacing²: band pieces smaller than this get no lines
MIN_LENGTH = 0.5  # output pixels: shorter clipped pieces are dropped
TRACE_TOLERANCE = 0.25  # output pixels: simplification of the traced band outlines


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


def band_regions(index: NDArray[np.int16], bands: int, scale: int) -> list[shapely.Geometry]:
    """Per band (0 = darkest) the pixels of that band as one (multi)polygon in output
    pixels, traced at the 0.5 level between pixel centres."""
    out = []
    for k in range(bands):  # at most 8
        mask = index == k
        rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
        if len(rows) == 0:
            out.append(shapely.Polygon())
            continue
        # the band's bounding box, padded by one empty pixel so every ring closes
        y0, x0 = rows[0], cols[0]
        z = np.pad(mask[y0:rows[-1] + 1, x0:cols[-1] + 1], 1).astype(np.float64)
        gen = contourpy.contour_generator(z=z, fill_type="ChunkCombinedOffsetOffset", name="serial")
        points, offsets, outer = gen.filled(0.5, 1.5)  # type: ignore[misc]
        xy = (np.asarray(points[0], np.float64) + [x0 - 0.5, y0 - 0.5]) / scale
        offs, outs = np.asarray(offsets[0], np.int64), np.asarray(outer[0], np.int64)
        ring_of_point = np.repeat(np.arange(len(offs) - 1), np.diff(offs))
        rings = shapely.linearrings(xy, indices=ring_of_point)
        polys = shapely.polygons(rings, indices=np.repeat(np.arange(len(outs) - 1), np.diff(outs)))
        out.append(shapely.simplify(shapely.multipolygons(polys), TRACE_TOLERANCE))
    return out


def hatch_lines(regions: list[shapely.Geometry], plan: HatchPlan, height: float) -> tuple[Polylines, Ints]:
    """Hatch lines of each band clipped to its region, and the band of each line.

    ``plan``: spacing and width in output pixels (the vector plan, scale 1).
    """
    parts: list[shapely.Geometry] = []
    band_of: list[Ints] = []
    for k, region in enumerate(regions):  # bands x directions: at most 16 clips
        s = float(plan.spacing[k])
        if s <= 0 or region.is_empty:
            continue
        polys = shapely.get_parts(region)
        keep = polys[shapely.area(polys) >= MIN_AREA * s * s]
        if len(keep) == 0:
            continue
        area = shapely.multipolygons(keep)
        shapely.prepare(area)
        angles = [plan.angle[k]] + ([plan.angle[k] + np.pi / 2] if plan.crossed[k] else [])
        for a in angles:
            lines = _parallel_lines(shapely.bounds(area), float(a), s, height)
            clipped = shapely.get_parts(shapely.intersection(lines, area))
            clipped = clipped[shapely.get_type_id(clipped) == 1]  # LineStrings (not touching points)
            clipped = clipped[shapely.length(clipped) >= MIN_LENGTH]
            parts.append(clipped)
            band_of.append(np.full(len(clipped), k, np.int64))
    if not parts:
        return Polylines.empty(), np.zeros(0, np.int64)
    geoms = np.concatenate(parts)
    xy, owner = shapely.get_coordinates(geoms, return_index=True)
    sizes = np.bincount(owner, minlength=len(geoms))
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    points = np.hstack([xy, np.zeros((len(xy), 1))])
    return Polylines(points, offsets, np.zeros(len(geoms), bool)), np.concatenate(band_of)


def _parallel_lines(bounds: Floats, angle: float, spacing: float, height: float) -> shapely.Geometry:
    """One MultiLineString: the lines g = m (integers m) across the box ``bounds``
    (xmin, ymin, xmax, ymax), g = (-x sin a + (H - y) cos a) / s."""
    x0, y0, x1, y1 = (float(v) for v in bounds)
    corners = np.array([[x0, y0], [x1, y0], [x0, y1], [x1, y1]])
    normal = np.array([-np.sin(angle), -np.cos(angle)])  # d g / d(x, y) × s, y down
    along = np.array([np.cos(angle), -np.sin(angle)])
    offset = height * np.cos(angle)  # g s = p . normal + H cos a
    g = (corners @ normal + offset) / spacing
    m = np.arange(np.ceil(g.min()), np.floor(g.max()) + 1)
    t = corners @ along
    foot = ((m * spacing - offset)[:, None]) * normal[None, :]  # |normal| = 1: the point of g = m nearest 0
    a = foot + along * (t.min() - 1.0)
    b = foot + along * (t.max() + 1.0)
    coords = np.stack([a, b], axis=1)
    return shapely.multilinestrings(shapely.linestrings(coords))


def contour_segments(prepared: PreparedMesh, view: View, items: NDArray[np.uint32] | None, scale: int) -> Floats:
    """(s, 2, 2) output-pixel (x, y) ends of the visible pieces of the occluding contours:
    object-space silhouette and boundary edges (whether or not the request draws them).
    ``items``: the item buffer at ``scale`` × the size, None when nothing is hidden."""
    features = prepared.features
    edges = np.vstack([silhouette_edges(features, prepared.centroids, view, prepared.manifold),
                       features.boundary_edges]).astype(np.int32)
    screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, view)
    if items is None:
        runs = all_visible(screen, edges)
    else:
        runs = edge_runs(screen, edges, edge_faces_of(edges, features.edges, features.edge_faces), items, scale)
    seg, nodes = run_segments(runs.select(True), edges, screen.points)
    ends: Floats = nodes[seg][:, :, :2]
    return ends

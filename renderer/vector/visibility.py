"""Projected edges against the item buffer: which parts of each edge are seen, exactly.

The item buffer (one buffer pixel per output pixel) names the nearest face at each pixel;
it only proposes *candidate occluders*, and the geometry decides:

- candidates of an edge: the faces seen in the 3×3 buffer pixels around samples every
  ``GATHER_STEP`` output pixels along it; where the buffer resolves the faces (their mean
  seen area is ``RESOLVED_AREA`` or more), also the faces across those faces' edges (the
  grazing faces at an occluder's rim are slivers that win no pixel) and, for mesh edges,
  every face around its two vertices (sub-pixel folds of a contour hide it the same way);
- per (edge, candidate) pair, the part of the edge that the candidate's projected triangle
  covers (strictly inside, by ``COVER_EPS``: an edge on an occluder's border, as coincident
  outlines are, stays visible) and where it is nearer than the edge by more than
  ``DEPTH_EPS``. On the projected segment ``P(t) = a + t (b - a)`` the barycentrics and the
  NDC depths of both are affine in t (a projective map keeps lines straight), so each
  condition is a half-line of t and the occluded part an interval: no sampling;
- an edge's hidden part is the union of its pairs' intervals. Where no candidate covers a
  gather sample (sheets of sub-pixel faces) and the pixel shows another face, that face's
  plane, with its slope over one buffer pixel as tolerance, stands for its sheet (not on
  contour edges, whose samples lie on the rim of their sheet);
- pieces shorter than ``MIN_RUN`` output pixels are noise: hidden gaps that short close,
  visible ends that short join the hidden piece beside them, hidden pieces that short go.

A silhouette edge lies on a depth discontinuity: its own faces never hide it and the
faces beyond it are farther, so it is neither dropped nor doubled. Parts off screen or
behind the eye are in neither state (no run).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from renderer.types import Edges
from renderer.vector import threads
from renderer.vector.intervals import clip_linear, contains, drop_short, pieces, union
from renderer.vector.occluders import (
    COVER_EPS,
    DEPTH_EPS,
    gather,
    items_around,
    not_nearer,
    occluded_intervals,
    unique_pairs,
    vertex_rings,
)
from renderer.vector.screen import Runs, Screen

__all__ = ["COVER_EPS", "DEPTH_EPS", "GATHER_STEP", "MIN_RUN", "RESOLVED_AREA", "Prepass", "Runs", "Screen",
           "all_visible", "contour_edges", "edge_faces_of", "edge_prepass", "edge_runs", "items_around",
           "occlusion_levels"]

MIN_RUN = 0.25  # output pixels: shorter visible or hidden pieces are noise
GATHER_STEP = 1.0  # output pixels between the samples that gather candidate occluders
RESOLVED_AREA = 1.5  # square output pixels: faces this large on average are resolved by the buffer
PART_SAMPLES = 8000  # gather samples per thread at least: smaller jobs run in one part (on small
# arrays numpy keeps the GIL, and two threads would take turns)

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]


def edge_faces_of(edges: Edges, all_edges: Edges, all_edge_faces: NDArray[np.int32]) -> NDArray[np.int32]:
    """(k, 2) int32: the faces of each row of ``edges`` (a subset of ``all_edges``, which is
    sorted lexicographically, as :class:`renderer.features.MeshFeatures` keeps it)."""
    n = int(all_edges.max()) + 1 if len(all_edges) else 1
    keys = all_edges[:, 0].astype(np.int64) * n + all_edges[:, 1]
    rows = np.searchsorted(keys, edges[:, 0].astype(np.int64) * n + edges[:, 1])
    return all_edge_faces[np.clip(rows, 0, max(len(keys) - 1, 0))]


@dataclass(frozen=True, eq=False)
class Prepass:
    """What :func:`edge_runs` computes before it looks at the buffer's pixels: the usable
    edges ``kept`` (k,) (rows of the edge list), their projected ends ``a, b`` (k, 3),
    lengths and in-frame parts ``lo, hi`` (k,), and the vertex rings' (kept index, face)
    pairs, in edge order (None: not made; :func:`edge_runs` makes them if it needs them)."""

    kept: Ints
    a: Floats
    b: Floats
    length: Floats
    lo: Floats
    hi: Floats
    rings: tuple[Ints, Ints] | None = None


def edge_prepass(screen: Screen, edges: Edges, shape: tuple[int, int], scale: int, *, ends: Screen | None = None,
                 rings: bool = False) -> Prepass:
    """:class:`Prepass` of ``edges`` for an item buffer of ``shape`` (H, W) at ``scale``;
    ``rings``: make the vertex rings (mesh edges only) whether or not the buffer will
    resolve the faces."""
    own = screen if ends is None else ends
    p = own.points
    a, b = p[edges[:, 0]], p[edges[:, 1]]
    length = np.hypot(*(b - a)[:, :2].T)
    h, w = shape
    lo, hi = _in_frame(a, b - a, w / scale, h / scale)
    usable = own.in_front[edges[:, 0]] & own.in_front[edges[:, 1]] & np.isfinite(length) & (lo < hi)
    kept = np.flatnonzero(usable)
    made = vertex_rings(screen, edges[kept]) if rings and (ends is None or ends is screen) and len(kept) else None
    return Prepass(kept, a[kept], b[kept], length[kept], lo[kept], hi[kept], made)


def edge_runs(
    screen: Screen, edges: Edges, edge_faces: NDArray[np.int32], items: NDArray[np.uint32],
    scale: int, *, step: float = GATHER_STEP, ends: Screen | None = None,
    neighbours: NDArray[np.int32] | Callable[[], NDArray[np.int32]] | None = None,
    prepass: Prepass | None = None,
) -> Runs:
    """Visible and hidden runs of ``edges`` (k, 2) against the item buffer ``items``.

    Parameters
    ----------
    items : (H, W) uint32
        Face id + 1 per buffer pixel (0 = background), row 0 the top, ``scale`` buffer
        pixels per output pixel.
    step : float
        Output pixels between the samples that gather candidate occluders.
    ends : Screen, optional
        The projected points ``edges`` index when they are not the mesh's vertices (curves
        across faces: no vertex rings); ``screen`` itself or None for mesh edges.
    neighbours : (f, 3) int32, optional
        The face across each edge of each face (-1: none,
        :attr:`renderer.prepared.PreparedMesh.face_neighbours`), or a function making them
        (called only where the buffer resolves the faces): the buffer's candidates'
        neighbours are candidates too.
    prepass : Prepass, optional
        :func:`edge_prepass` of the same arguments, made before the buffer was (while the
        driver drew it).

    An edge's runs depend on that edge alone, so a large job is cut into contiguous parts
    of about equal sample counts, traced on both cores (:mod:`renderer.vector.threads`)
    and put back in order: the same runs as in one part.
    """
    pre = prepass if prepass is not None else edge_prepass(screen, edges, items.shape, scale, ends=ends)
    kept, a, b, length, lo, hi = pre.kept, pre.a, pre.b, pre.length, pre.lo, pre.hi
    if len(kept) == 0:
        empty = np.zeros(0, np.int64)
        return Runs(empty, empty.astype(np.float64), empty.astype(np.float64), empty.astype(bool))
    # Mean area of a face seen, in output pixels: covered pixels over half the faces (the
    # front ones, of a closed mesh). Where faces are about a pixel or less, the buffer's
    # pixels already sample the sheets as finely as they are drawn: no rings, no neighbours.
    resolved = bool(2.0 * np.count_nonzero(items) / (scale * scale * max(len(screen.faces), 1)) >= RESOLVED_AREA)
    rings = (ends is None or ends is screen) and resolved
    across = (neighbours() if callable(neighbours) else neighbours) if resolved else None
    samples = np.maximum(1, np.ceil(length * (hi - lo) / step))  # as gather() takes them
    made = pre.rings if rings else None
    first_ring = None if made is None else np.searchsorted(made[0], np.arange(len(kept) + 1))

    def part(at: slice) -> tuple[Runs, Ints]:
        rows = kept[at]
        ring_pairs = None
        if made is not None and first_ring is not None:  # the prepass's, this part's edges renumbered
            span = slice(int(first_ring[at.start]), int(first_ring[at.stop]))
            ring_pairs = (made[0][span] - at.start, made[1][span])
        elif rings:
            ring_pairs = vertex_rings(screen, edges[rows])
        runs = _runs(screen, edges[rows], edge_faces[rows], a[at], b[at], length[at], lo[at], hi[at],
                     items, scale, step, across, ring_pairs)
        return runs, rows

    return Runs.concat(threads.map_parts(part, threads.split(samples, PART_SAMPLES)))


def _runs(
    screen: Screen, edges: Edges, faces: NDArray[np.int32], a: Floats, b: Floats, length: Floats, lo: Floats,
    hi: Floats, items: NDArray[np.uint32], scale: int, step: float, neighbours: NDArray[np.int32] | None,
    rings: tuple[Ints, Ints] | None,
) -> Runs:
    """:func:`edge_runs` of usable edges (k, 2) whose faces (k, 2), projected ends ``a, b``
    (k, 3), lengths and in-frame parts ``lo, hi`` (k,) are given; ``neighbours`` and the
    vertex rings' (edge, face) pairs (:func:`vertex_rings`) where the buffer resolves the
    faces. Runs number the edges 0..k-1."""
    mine = faces.astype(np.int64)
    # Candidate occluders: the faces seen in the 3x3 buffer pixels around samples along
    # each edge and the faces across their edges (grazing faces at an occluder's rim are
    # slivers that win no pixel); for mesh edges, the faces around its two vertices
    # (sub-pixel folds at a contour hide it without winning a pixel).
    sample_edge, sample_t, centre, around = gather(items, scale, a, b, length, lo, hi, step)
    pe, pf = unique_pairs(np.repeat(sample_edge, 9), around.ravel(), mine, len(screen.faces))
    pair_edge, pair_face = [pe], [pf]
    if neighbours is not None:
        pair_edge.append(np.repeat(pe, 3))
        pair_face.append(neighbours[pf].ravel().astype(np.int64))
    if rings is not None:
        pair_edge.append(rings[0])
        pair_face.append(rings[1])
    if len(pair_edge) > 1:
        pe, pf = unique_pairs(np.concatenate(pair_edge), np.concatenate(pair_face), mine, len(screen.faces))

    # Exact: where each candidate's projected triangle covers the edge, and where it is
    # nearer there than the edge (both affine in t, so both are intervals of t).
    cover_lo, cover_hi, near_lo, near_hi = occluded_intervals(screen, pe, pf, a, b, lo, hi)
    hidden_parts = [(pe, near_lo, near_hi)]
    # Where no candidate covers a sample (sheets of sub-pixel faces) and the pixel's face is
    # another's, that face's plane with the slope tolerance stands for its sheet (not on
    # contours: a contour's samples are on the rim of their sheet).
    loose = (centre >= 0) & (centre != mine[sample_edge, 0]) & (centre != mine[sample_edge, 1])
    loose &= ~contains(union(pe, cover_lo, cover_hi), sample_edge, sample_t)
    loose[loose] = ~contour_edges(screen, faces[sample_edge[loose]])
    if loose.any():
        at = np.flatnonzero(loose)
        pos = a[sample_edge[at]] + (b - a)[sample_edge[at]] * sample_t[at, None]
        edge_slope = np.abs(b[:, 2] - a[:, 2]) / np.maximum(length, 1e-9)  # NDC depth per pixel
        at = at[~not_nearer(screen, centre[at], pos, 1.0 / scale, edge_slope[sample_edge[at]] / scale)]
        half = 0.5 * step / np.maximum(length[sample_edge[at]], 1e-9)
        hidden_parts.append((sample_edge[at], sample_t[at] - half, sample_t[at] + half))
    he, hl, hh = (np.concatenate(part) for part in zip(*hidden_parts, strict=True))
    # Pieces under MIN_RUN output pixels are noise: gaps that short close, a visible piece
    # that short at an end joins the hidden one beside it, hidden pieces that short go.
    minimum = MIN_RUN / np.maximum(length, 1e-9)
    he, hl, hh = union(he, np.maximum(hl, lo[he]), np.minimum(hh, hi[he]), gap=minimum)
    hl = np.where(hl - lo[he] < minimum[he], lo[he], hl)
    hh = np.where(hi[he] - hh < minimum[he], hi[he], hh)
    hidden = drop_short((he, hl, hh), minimum)
    edge, t0, t1, inside = pieces(hidden, lo, hi, np.arange(len(edges)))
    return Runs(edge, t0, t1, ~inside)


def _in_frame(a: Floats, d: Floats, width: float, height: float) -> tuple[Floats, Floats]:
    """(k,) lo, hi: the part of each segment ``a + t d`` (t in [0, 1]) inside the frame
    ``[0, width] x [0, height]`` in pixels (Liang-Barsky; empty: ``lo >= hi``)."""
    lo, hi = np.zeros(len(a)), np.ones(len(a))
    for axis, size in ((0, width), (1, height)):
        lo, hi = clip_linear(lo, hi, a[:, axis], d[:, axis])  # x >= 0
        lo, hi = clip_linear(lo, hi, size - a[:, axis], -d[:, axis])  # x <= size
    return lo, hi

def contour_edges(screen: Screen, edge_faces: NDArray[np.int32]) -> NDArray[np.bool_]:
    """(k,) bool: boundary edges and edges whose two faces face opposite ways on screen
    (signed projected area: the rasteriser's own front/back test)."""
    one = edge_faces[:, 1] < 0
    f1 = np.where(one, edge_faces[:, 0], edge_faces[:, 1])
    area0, area1 = _signed_area(screen, edge_faces[:, 0]), _signed_area(screen, f1)
    flips: NDArray[np.bool_] = one | (np.sign(area0) != np.sign(area1))
    return flips


def _signed_area(screen: Screen, face: NDArray[np.int32] | Ints) -> Floats:
    tri = screen.points[screen.faces[face]]
    area: Floats = ((tri[:, 1, 0] - tri[:, 0, 0]) * (tri[:, 2, 1] - tri[:, 0, 1])
                    - (tri[:, 1, 1] - tri[:, 0, 1]) * (tri[:, 2, 0] - tri[:, 0, 0]))
    return area


def all_visible(screen: Screen, edges: Edges) -> Runs:
    """Every usable edge whole and visible (``hidden.mode = show``: no removal)."""
    keep = np.flatnonzero(screen.in_front[edges[:, 0]] & screen.in_front[edges[:, 1]])
    ones = np.ones(len(keep))
    return Runs(keep.astype(np.int64), ones * 0.0, ones, np.ones(len(keep), bool))


def occlusion_levels(
    screen: Screen, edges: Edges, edge_faces: NDArray[np.int32], runs: Runs, layers: list[NDArray[np.uint32]],
    scale: int, *, step: float = 0.25, ends: Screen | None = None,
) -> tuple[Runs, Ints]:
    """Hidden ``runs`` split where their occlusion level changes, and each piece's level.

    The runs' samples are taken again (as :func:`sample_states` does). A sample's level is
    the number of peeled layers (``layers``: face id + 1 per buffer pixel, nearest first,
    from :class:`renderer.gl.peel.DepthPeel`) whose face there is not one of the edge's own
    and whose plane, at the sample's exact position, is nearer than the sample beyond the
    plane's slope over one buffer pixel (:func:`renderer.vector.occluders.not_nearer`): the surfaces crossed by the
    sample's ray on the way from the eye.

    Returns
    -------
    runs : Runs, level : (r,) int64 (at most ``len(layers)``).
    """
    if len(runs.edge) == 0:
        return runs, np.zeros(0, np.int64)
    own = screen if ends is None else ends
    p = own.points
    a, b = p[edges[:, 0]], p[edges[:, 1]]
    length = np.hypot(*(b - a)[:, :2].T)
    cells = np.maximum(1, np.ceil(np.nan_to_num(length) / step)).astype(np.int64)[runs.edge]
    first = np.rint(runs.t0 * cells).astype(np.int64)
    count = np.maximum(np.rint(runs.t1 * cells).astype(np.int64) - first, 1)
    run = np.repeat(np.arange(len(runs.edge)), count)
    cell = first[run] + np.arange(len(run)) - np.repeat(np.cumsum(count) - count, count)
    edge = runs.edge[run]
    t = (cell + 0.5) / cells[run]
    pos = a[edge] + (b - a)[edge] * t[:, None]
    h, w = layers[0].shape
    px = np.clip(np.floor(pos[:, 0] * scale).astype(np.int64), 0, w - 1)
    py = np.clip(np.floor(pos[:, 1] * scale).astype(np.int64), 0, h - 1)
    mine = edge_faces[edge]
    slope = (np.abs(b[:, 2] - a[:, 2]) / np.maximum(length, 1e-9))[edge] / scale
    level = np.zeros(len(run), np.int64)
    for layer in layers:  # a few layers, each vectorised over every sample
        face = layer[py, px].astype(np.int64) - 1
        other = np.flatnonzero((face >= 0) & (face != mine[:, 0]) & (face != mine[:, 1]))
        nearer = ~not_nearer(screen, face[other], pos[other], 1.0 / scale, slope[other])
        level[other] += nearer
    change = np.ones(len(run), bool)
    change[1:] = (run[1:] != run[:-1]) | (level[1:] != level[:-1])
    starts = np.flatnonzero(change)
    ends_ = np.append(starts[1:], len(run)) - 1
    piece_cells = cells[run[starts]]
    pieces = Runs(edge[starts], cell[starts] / piece_cells, (cell[ends_] + 1) / piece_cells,
                  np.zeros(len(starts), bool))
    return pieces, level[starts]

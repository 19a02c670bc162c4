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

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from renderer.camera import View
from renderer.types import Edges, Faces, Points
from renderer.vector.distinct import distinct
from renderer.vector.intervals import clip_linear, contains, drop_short, pieces, union

DEPTH_EPS = 1e-5  # NDC depth: equal within rounding
COVER_EPS = 1e-6  # barycentric: a triangle covers points this far inside its edges (an edge on an
# occluder's border, as coincident outlines are, stays visible; gaps at shared borders close)
MIN_RUN = 0.25  # output pixels: shorter visible or hidden pieces are noise
GATHER_STEP = 1.0  # output pixels between the samples that gather candidate occluders
RESOLVED_AREA = 1.5  # square output pixels: faces this large on average are resolved by the buffer

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class Screen:
    """A mesh projected for one view.

    Attributes
    ----------
    points : (n, 3) float64
        Pixel x, pixel y (row 0 at the top), NDC depth in [-1, 1], per vertex.
    in_front : (n,) bool
        Vertices in front of the eye (clip w > 0); edges touching others are off.
    faces : (f, 3) int32
    """

    points: Floats
    in_front: NDArray[np.bool_]
    faces: Faces

    @staticmethod
    def project(vertices: Points, faces: Faces, view: View) -> Screen:
        m = view.mvp
        homo = vertices.astype(np.float64) @ m[:, :3].T + m[:, 3]
        w = homo[:, 3]
        in_front = w > 1e-12
        safe = np.where(in_front, w, 1.0)[:, None]
        ndc = homo[:, :3] / safe
        x = (ndc[:, 0] * 0.5 + 0.5) * view.width
        y = (0.5 - ndc[:, 1] * 0.5) * view.height
        return Screen(np.stack([x, y, ndc[:, 2]], axis=1), in_front, faces)

    @staticmethod
    def ends(points: Points, view: View) -> Screen:
        """``points`` (n, 3) of lines of their own (curves crossing faces) projected, no faces."""
        return Screen.project(points, np.zeros((0, 3), np.int32), view)


@dataclass(frozen=True, eq=False)
class Runs:
    """Maximal pieces of edges with one visibility state.

    Attributes
    ----------
    edge : (r,) int64
        Row of the edge list each run lies on; runs in edge order, then along the edge.
    t0, t1 : (r,) float64
        Start and end as fractions of the edge from its first vertex (0 and 1 at vertices).
    visible : (r,) bool
    """

    edge: Ints
    t0: Floats
    t1: Floats
    visible: NDArray[np.bool_]

    def select(self, visible: bool) -> Runs:
        keep = self.visible == visible
        return Runs(self.edge[keep], self.t0[keep], self.t1[keep], self.visible[keep])


def edge_faces_of(edges: Edges, all_edges: Edges, all_edge_faces: NDArray[np.int32]) -> NDArray[np.int32]:
    """(k, 2) int32: the faces of each row of ``edges`` (a subset of ``all_edges``, which is
    sorted lexicographically, as :class:`renderer.features.MeshFeatures` keeps it)."""
    n = int(all_edges.max()) + 1 if len(all_edges) else 1
    keys = all_edges[:, 0].astype(np.int64) * n + all_edges[:, 1]
    rows = np.searchsorted(keys, edges[:, 0].astype(np.int64) * n + edges[:, 1])
    return all_edge_faces[np.clip(rows, 0, max(len(keys) - 1, 0))]


def edge_runs(
    screen: Screen, edges: Edges, edge_faces: NDArray[np.int32], items: NDArray[np.uint32],
    scale: int, *, step: float = GATHER_STEP, ends: Screen | None = None,
    neighbours: NDArray[np.int32] | None = None,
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
        :attr:`renderer.prepared.PreparedMesh.face_neighbours`): the buffer's candidates'
        neighbours are candidates too.
    """
    own = screen if ends is None else ends
    p = own.points
    a, b = p[edges[:, 0]], p[edges[:, 1]]
    length = np.hypot(*(b - a)[:, :2].T)
    h, w = items.shape
    lo, hi = _in_frame(a, b - a, w / scale, h / scale)
    usable = own.in_front[edges[:, 0]] & own.in_front[edges[:, 1]] & np.isfinite(length) & (lo < hi)
    kept = np.flatnonzero(usable)
    if len(kept) == 0:
        empty = np.zeros(0, np.int64)
        return Runs(empty, empty.astype(np.float64), empty.astype(np.float64), empty.astype(bool))
    a, b, length, lo, hi = a[kept], b[kept], length[kept], lo[kept], hi[kept]
    mine = edge_faces[kept].astype(np.int64)

    # Candidate occluders: the faces seen in the 3x3 buffer pixels around samples along
    # each edge and the faces across their edges (grazing faces at an occluder's rim are
    # slivers that win no pixel); for mesh edges, the faces around its two vertices
    # (sub-pixel folds at a contour hide it without winning a pixel).
    sample_edge, sample_t, centre = _gather(items, scale, a, b, length, lo, hi, step)
    pair_edge = [np.repeat(sample_edge, 9)]
    pair_face = [items_around(items, sample_edge, sample_t, a, b, scale).ravel()]
    # Mean area of a face seen, in output pixels: covered pixels over half the faces (the
    # front ones, of a closed mesh). Where faces are about a pixel or less, the buffer's
    # pixels already sample the sheets as finely as they are drawn: no rings, no neighbours.
    resolved = 2.0 * np.count_nonzero(items) / (scale * scale * max(len(screen.faces), 1)) >= RESOLVED_AREA
    pe, pf = _unique_pairs(np.concatenate(pair_edge), np.concatenate(pair_face), mine, len(screen.faces))
    if neighbours is not None and resolved:
        pair_edge, pair_face = [pe, np.repeat(pe, 3)], [pf, neighbours[pf].ravel().astype(np.int64)]
    else:
        pair_edge, pair_face = [pe], [pf]
    if (ends is None or ends is screen) and resolved:
        ring_edge, ring_face = _vertex_rings(screen, edges[kept])
        pair_edge.append(ring_edge)
        pair_face.append(ring_face)
    pe, pf = _unique_pairs(np.concatenate(pair_edge), np.concatenate(pair_face), mine, len(screen.faces))

    # Exact: where each candidate's projected triangle covers the edge, and where it is
    # nearer there than the edge (both affine in t, so both are intervals of t).
    cover_lo, cover_hi, near_lo, near_hi = _occluded_intervals(screen, pe, pf, a, b, lo, hi)
    hidden_parts = [(pe, near_lo, near_hi)]
    # Where no candidate covers a sample (sheets of sub-pixel faces) and the pixel's face is
    # another's, that face's plane with the slope tolerance stands for its sheet (not on
    # contours: a contour's samples are on the rim of their sheet).
    loose = (centre >= 0) & (centre != mine[sample_edge, 0]) & (centre != mine[sample_edge, 1])
    loose &= ~contains(union(pe, cover_lo, cover_hi), sample_edge, sample_t)
    loose[loose] = ~contour_edges(screen, edge_faces[kept[sample_edge[loose]]])
    if loose.any():
        at = np.flatnonzero(loose)
        pos = a[sample_edge[at]] + (b - a)[sample_edge[at]] * sample_t[at, None]
        edge_slope = np.abs(b[:, 2] - a[:, 2]) / np.maximum(length, 1e-9)  # NDC depth per pixel
        at = at[~_not_nearer(screen, centre[at], pos, 1.0 / scale, edge_slope[sample_edge[at]] / scale)]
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
    edge, t0, t1, inside = pieces(hidden, lo, hi, np.arange(len(kept)))
    return Runs(kept[edge], t0, t1, ~inside)


def _in_frame(a: Floats, d: Floats, width: float, height: float) -> tuple[Floats, Floats]:
    """(k,) lo, hi: the part of each segment ``a + t d`` (t in [0, 1]) inside the frame
    ``[0, width] x [0, height]`` in pixels (Liang-Barsky; empty: ``lo >= hi``)."""
    lo, hi = np.zeros(len(a)), np.ones(len(a))
    for axis, size in ((0, width), (1, height)):
        lo, hi = clip_linear(lo, hi, a[:, axis], d[:, axis])  # x >= 0
        lo, hi = clip_linear(lo, hi, size - a[:, axis], -d[:, axis])  # x <= size
    return lo, hi


def _gather(
    items: NDArray[np.uint32], scale: int, a: Floats, b: Floats, length: Floats, lo: Floats, hi: Floats,
    step: float,
) -> tuple[Ints, Floats, Ints]:
    """Samples every ``step`` output pixels along each edge's part in the frame (cell
    centres): their edge (s,), parameter t (s,) and the face seen at their pixel (s,), -1
    for the background."""
    cells = np.maximum(1, np.ceil(length * (hi - lo) / step)).astype(np.int64)
    edge = np.repeat(np.arange(len(a)), cells)
    cell = np.arange(len(edge)) - np.repeat(np.cumsum(cells) - cells, cells)
    t = lo[edge] + (hi - lo)[edge] * (cell + 0.5) / cells[edge]
    px, py = _pixel(items, a[edge] + (b - a)[edge] * t[:, None], scale)
    return edge, t, items[py, px].astype(np.int64) - 1


def _pixel(items: NDArray[np.uint32], pos: Floats, scale: int) -> tuple[Ints, Ints]:
    h, w = items.shape
    px = np.clip(np.floor(pos[:, 0] * scale).astype(np.int64), 0, w - 1)
    py = np.clip(np.floor(pos[:, 1] * scale).astype(np.int64), 0, h - 1)
    return px, py


def items_around(items: NDArray[np.uint32], edge: Ints, t: Floats, a: Floats, b: Floats, scale: int) -> Ints:
    """(s, 9) int64: the faces seen in the 3x3 buffer pixels around each sample ``t`` on
    ``edge`` (s,), -1 for the background."""
    h, w = items.shape
    px, py = _pixel(items, a[edge] + (b - a)[edge] * t[:, None], scale)
    ys = np.clip(py[:, None] + np.repeat(np.arange(-1, 2), 3), 0, h - 1)
    xs = np.clip(px[:, None] + np.tile(np.arange(-1, 2), 3), 0, w - 1)
    out: Ints = items[ys, xs].astype(np.int64) - 1
    return out


def _vertex_rings(screen: Screen, edges: Edges) -> tuple[Ints, Ints]:
    """(edge row, face) pairs: every face touching either vertex of each edge."""
    mark = np.zeros(len(screen.points), bool)
    mark[edges.ravel()] = True
    touching = np.flatnonzero(mark[screen.faces].any(axis=1))
    corners = screen.faces[touching]
    at = mark[corners]
    vertex = corners[at].astype(np.int64)
    face = np.repeat(touching, 3)[at.ravel()].astype(np.int64)
    order = np.argsort(vertex, kind="stable")
    vertex, face = vertex[order], face[order]
    ends = edges.ravel().astype(np.int64)
    first = np.searchsorted(vertex, ends)
    count = np.searchsorted(vertex, ends, side="right") - first
    owner = np.repeat(np.arange(len(ends)) // 2, count)
    offset = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    return owner, face[np.repeat(first, count) + offset]


def _unique_pairs(edge: Ints, face: Ints, mine: Ints, n_faces: int) -> tuple[Ints, Ints]:
    """The distinct (edge, face) pairs, background and the edge's own faces left out."""
    keep = (face >= 0) & (face != mine[edge, 0]) & (face != mine[edge, 1])
    key = distinct(edge[keep] * n_faces + face[keep])
    return key // n_faces, key % n_faces


def _occluded_intervals(
    screen: Screen, edge: Ints, face: Ints, a: Floats, b: Floats, lo: Floats, hi: Floats,
) -> tuple[Floats, Floats, Floats, Floats]:
    """Per (edge, face) pair (m,): the interval of t in ``[lo, hi]`` where the face's
    projected triangle covers ``a + t (b - a)`` (barycentrics ``>= COVER_EPS``), and the
    part of it where the face is nearer than the edge by more than ``DEPTH_EPS`` (empty:
    ``lo > hi``).

    On the segment a barycentric ``w_i = cross(q - p, P(t) - p) / area`` (edge ``p -> q``
    opposite corner ``i``) is affine in t, and so is the face's NDC depth ``sum w_i z_i``
    (NDC depth is affine in screen space); edge-on faces cover nothing.
    """
    tri = screen.points[screen.faces[face]]
    pa, d = a[edge], (b - a)[edge]
    c0, c1, c2 = tri[:, 0], tri[:, 1], tri[:, 2]
    area = (c1[:, 0] - c0[:, 0]) * (c2[:, 1] - c0[:, 1]) - (c1[:, 1] - c0[:, 1]) * (c2[:, 0] - c0[:, 0])
    ok = np.abs(area) > 1e-9
    inv = 1.0 / np.where(ok, area, 1.0)
    c_lo, c_hi = np.where(ok, lo[edge], np.inf), hi[edge].copy()
    z_alpha, z_beta = np.zeros(len(edge)), np.zeros(len(edge))
    for p, q, z in ((c1, c2, c0[:, 2]), (c2, c0, c1[:, 2]), (c0, c1, c2[:, 2])):
        ex, ey = q[:, 0] - p[:, 0], q[:, 1] - p[:, 1]
        alpha = (ex * (pa[:, 1] - p[:, 1]) - ey * (pa[:, 0] - p[:, 0])) * inv
        beta = (ex * d[:, 1] - ey * d[:, 0]) * inv
        c_lo, c_hi = clip_linear(c_lo, c_hi, alpha - COVER_EPS, beta)
        z_alpha += alpha * z
        z_beta += beta * z
    # nearer: (edge depth) - (face depth) - DEPTH_EPS > 0, affine in t
    n_lo, n_hi = clip_linear(c_lo, c_hi, pa[:, 2] - z_alpha - DEPTH_EPS, d[:, 2] - z_beta)
    return c_lo, c_hi, n_lo, n_hi


def _not_nearer(
    screen: Screen, face: Ints, pos: Floats, pixel: float, slack: Floats
) -> NDArray[np.bool_]:
    """(m,) bool: the plane of ``face`` at ``pos`` (x, y) is not nearer than ``pos`` (z),
    within the plane's slope over one ``pixel`` plus ``slack`` (m,) (NDC depth).

    The plane through the projected corners ``a, b, c`` (x, y, NDC z) has normal
    ``n = (b - a) × (c - a)``; ``z(x, y) = a_z - (n_x (x - a_x) + n_y (y - a_y)) / n_z`` and
    its slope is ``|(n_x, n_y)| / |n_z|`` per pixel. Edge-on faces (n_z ≈ 0) hide nothing.
    """
    tri = screen.points[screen.faces[face]]
    a = tri[:, 0]
    n = np.cross(tri[:, 1] - a, tri[:, 2] - a)
    flat = np.abs(n[:, 2]) > 1e-12
    nz = np.where(flat, n[:, 2], 1.0)
    z = a[:, 2] - (n[:, 0] * (pos[:, 0] - a[:, 0]) + n[:, 1] * (pos[:, 1] - a[:, 1])) / nz
    slope = np.hypot(n[:, 0], n[:, 1]) / np.abs(nz)
    return ~flat | (z >= pos[:, 2] - slope * pixel - slack - DEPTH_EPS)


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
    plane's slope over one buffer pixel (:func:`_not_nearer`): the surfaces crossed by the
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
        nearer = ~_not_nearer(screen, face[other], pos[other], 1.0 / scale, slope[other])
        level[other] += nearer
    change = np.ones(len(run), bool)
    change[1:] = (run[1:] != run[:-1]) | (level[1:] != level[:-1])
    starts = np.flatnonzero(change)
    ends_ = np.append(starts[1:], len(run)) - 1
    piece_cells = cells[run[starts]]
    pieces = Runs(edge[starts], cell[starts] / piece_cells, (cell[ends_] + 1) / piece_cells,
                  np.zeros(len(starts), bool))
    return pieces, level[starts]

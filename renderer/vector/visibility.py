"""Projected edges sampled against the item buffer: which parts of each edge are seen.

Each edge is projected to pixels and sampled every ``step`` output pixels (cell centres of
``n = ceil(length / step)`` equal cells). At each sample the item buffer names the nearest
face there. The sample is *visible* when

- no face is there (background; a silhouette sits on the rim of its own surface), or
- the face is one of the edge's own faces, or
- that face's plane, evaluated exactly at the sample's sub-pixel position, is not nearer than
  the sample by more than a tolerance: the depth slopes of the plane and of the edge times
  one buffer pixel, plus ``DEPTH_EPS``. The slope terms absorb the buffer's pixel
  quantisation (a face seen at the pixel centre that just misses the sample, a silhouette
  edge receding along its own rim).

Where faces seen in the 3×3 pixels around the sample cover its exact position, the
nearest of them (other than the edge's own) decides instead, with no slope tolerance:
this is exact wherever faces are at least a buffer pixel wide. Where none does, a sample
on a contour edge (boundary, or faces facing opposite ways on screen) is on its sheet's
rim and visible; elsewhere the plane test above stands for the sheet of sub-pixel faces. A silhouette edge lies exactly on a depth
discontinuity: its pixels show its own face, the background or a farther surface, all of
which count as visible, so it is never dropped, and it is one edge, so never doubled.

Samples off screen or behind the eye are *off* (drawn in neither layer). Consecutive samples
of one edge with one state form a run; runs of at most ``MAX_FLICKER`` samples between two
runs of the other state, or at an edge's end beside a longer run, are flipped (quantisation
noise along contours and at contour vertices, under half a pixel).

NDC depth is affine along a projected segment (a projective map keeps lines straight), so
sample depths interpolate linearly in screen space, under perspective too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from renderer.camera import View
from renderer.types import Edges, Faces, Points

DEPTH_EPS = 1e-5  # NDC depth: equal within rounding
COVER_EPS = 1e-6  # barycentric: a triangle covers points this far outside its edges
MAX_FLICKER = 2  # samples: shorter interruptions of a run are quantisation noise
HIDDEN, VISIBLE, OFF = 0, 1, 2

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


def sample_states(
    screen: Screen, edges: Edges, edge_faces: NDArray[np.int32], items: NDArray[np.uint32],
    scale: int, *, step: float = 0.25, ends: Screen | None = None,
) -> tuple[Ints, Ints, Ints, NDArray[np.int8]]:
    """Sample every edge and classify each sample.

    Parameters
    ----------
    items : (H, W) uint32
        Face id + 1 per buffer pixel (0 = background), row 0 the top, ``scale`` buffer
        pixels per output pixel.
    step : float
        Output pixels between samples.
    ends : Screen, optional
        The projected points ``edges`` index when they are not the mesh's vertices.

    Returns
    -------
    edge : (s,) int64, cell : (s,) int64, cells : (k,) int64, state : (s,) int8
        Sample ``i`` is the centre of cell ``cell[i]`` of ``cells[edge[i]]`` on its edge;
        ``state`` is HIDDEN, VISIBLE or OFF.
    """
    own = screen if ends is None else ends
    p = own.points
    a, b = p[edges[:, 0]], p[edges[:, 1]]
    length = np.hypot(*(b - a)[:, :2].T)
    usable = own.in_front[edges[:, 0]] & own.in_front[edges[:, 1]] & np.isfinite(length)
    cells = np.where(usable, np.maximum(1, np.ceil(np.nan_to_num(length) / step)), 0).astype(np.int64)
    edge = np.repeat(np.arange(len(edges)), cells)
    cell = np.arange(len(edge)) - np.repeat(np.cumsum(cells) - cells, cells)
    t = (cell + 0.5) / cells[edge]
    pos = a[edge] + (b - a)[edge] * t[:, None]

    h, w = items.shape
    px = np.floor(pos[:, 0] * scale).astype(np.int64)
    py = np.floor(pos[:, 1] * scale).astype(np.int64)
    inside = (px >= 0) & (px < w) & (py >= 0) & (py < h)
    state = np.full(len(edge), OFF, np.int8)
    idx = np.flatnonzero(inside)
    face = items[py[idx], px[idx]].astype(np.int64) - 1  # -1: background
    seen = (face < 0) | (face == edge_faces[edge[idx], 0]) | (face == edge_faces[edge[idx], 1])
    other = np.flatnonzero(~seen)
    # Exact where the buffer allows: the faces around the sample's pixel that cover its
    # sub-pixel position decide, by their depth there (the pixel's own face may just miss it).
    sample = idx[other]
    covered, nearest = _nearest_cover(screen, items, px[sample], py[sample], pos[sample],
                                      edge_faces[edge[sample]])
    # Uncovered: on a contour edge the sample is on the rim of its sheet (visible); elsewhere
    # the pixel's face plane, extrapolated with the slope tolerance, stands for its sheet.
    edge_slope = np.abs(b[:, 2] - a[:, 2]) / np.maximum(length, 1e-9)  # NDC depth per pixel
    guess = _not_nearer(screen, face[other], pos[sample], 1.0 / scale, edge_slope[edge[sample]] / scale)
    guess |= contour_edges(screen, edge_faces[edge[sample]])
    seen[other] = np.where(covered, nearest >= pos[sample, 2] - DEPTH_EPS, guess)
    state[idx] = np.where(seen, VISIBLE, HIDDEN)
    return edge, cell, cells, state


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


def _nearest_cover(
    screen: Screen, items: NDArray[np.uint32], px: Ints, py: Ints, pos: Floats,
    own: NDArray[np.int32],
) -> tuple[NDArray[np.bool_], Floats]:
    """Among the faces seen in the 3×3 buffer pixels around each sample, those other than
    ``own`` (m, 2) whose projected triangle covers the sample's (x, y) exactly.

    Returns
    -------
    covered : (m,) bool, one such face or more; nearest : (m,) float64 NDC depth of the
    nearest one at (x, y) (+inf where none).
    """
    h, w = items.shape
    nearest = np.full(len(px), np.inf)
    centre = items[py, px].astype(np.int64) - 1
    for dy in (-1, 0, 1):  # nine fixed offsets, each vectorised over every sample
        for dx in (-1, 0, 1):
            face = items[np.clip(py + dy, 0, h - 1), np.clip(px + dx, 0, w - 1)].astype(np.int64) - 1
            cand = (face >= 0) & (face != own[:, 0]) & (face != own[:, 1])
            if dx or dy:  # the centre's face again: done once
                cand &= face != centre
            at = np.flatnonzero(cand)
            z = _cover_depth(screen.points[screen.faces[face[at]]], pos[at])
            nearest[at] = np.minimum(nearest[at], z)
    return np.isfinite(nearest), nearest


def _cover_depth(tri: Floats, pos: Floats) -> Floats:
    """(m,) NDC depth at ``pos`` (m, 3) of triangles ``tri`` (m, 3, 3) that cover it
    (barycentrics ``>= -COVER_EPS``), +inf elsewhere and for edge-on triangles."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    ok = np.abs(area) > 1e-9
    area = np.where(ok, area, 1.0)

    def edge(p: Floats, q: Floats) -> Floats:  # twice the signed area of (p, q, pos)
        e: Floats = (q[:, 0] - p[:, 0]) * (pos[:, 1] - p[:, 1]) - (q[:, 1] - p[:, 1]) * (pos[:, 0] - p[:, 0])
        return e

    wa, wb, wc = edge(b, c) / area, edge(c, a) / area, edge(a, b) / area
    inside = ok & (wa >= -COVER_EPS) & (wb >= -COVER_EPS) & (wc >= -COVER_EPS)
    z = wa * a[:, 2] + wb * b[:, 2] + wc * c[:, 2]
    out: Floats = np.where(inside, z, np.inf)
    return out


def runs_from_states(edge: Ints, cell: Ints, cells: Ints, state: NDArray[np.int8]) -> Runs:
    """Split the samples into runs, flip flicker, drop off runs."""
    starts, run_state = _run_starts(edge, state)
    lengths = np.diff(np.append(starts, len(edge)))
    same_edge_prev = np.r_[False, edge[starts[1:]] == edge[starts[:-1]]]
    same_edge_next = np.r_[same_edge_prev[1:], False]
    prev_state = np.r_[-1, run_state[:-1]]
    next_state = np.r_[run_state[1:], -1]
    short = lengths <= MAX_FLICKER
    # Between two runs of one other state, or at an edge's end next to a longer run of the
    # other state (a vertex on a contour: the plane tolerance spills past it).
    between = same_edge_prev & same_edge_next & (prev_state == next_state)
    at_start = ~same_edge_prev & same_edge_next & np.r_[~short[1:], False]
    at_end = same_edge_prev & ~same_edge_next & np.r_[False, ~short[:-1]]
    flicker = short & (run_state != OFF) & (
        (between & (prev_state != run_state) & (prev_state != OFF))
        | (at_start & (next_state != OFF)) | (at_end & (prev_state != OFF))
    )
    target = np.where(at_start, next_state, prev_state)
    if flicker.any():
        state = state.copy()
        run_of = np.repeat(np.arange(len(starts)), lengths)
        flip = flicker[run_of]
        state[flip] = target[run_of[flip]]
        starts, run_state = _run_starts(edge, state)
    ends = np.append(starts[1:], len(edge)) - 1
    keep = run_state != OFF
    starts, ends = starts[keep], ends[keep]
    run_edge = edge[starts]
    t0 = cell[starts] / cells[run_edge]
    t1 = (cell[ends] + 1) / cells[run_edge]
    return Runs(run_edge, t0, t1, run_state[keep] == VISIBLE)


def _run_starts(edge: Ints, state: NDArray[np.int8]) -> tuple[Ints, NDArray[np.int8]]:
    change = np.ones(len(edge), bool)
    change[1:] = (edge[1:] != edge[:-1]) | (state[1:] != state[:-1])
    starts = np.flatnonzero(change)
    return starts, state[starts]


def edge_runs(
    screen: Screen, edges: Edges, edge_faces: NDArray[np.int32], items: NDArray[np.uint32],
    scale: int, *, step: float = 0.25, ends: Screen | None = None,
) -> Runs:
    """Visible and hidden runs of ``edges`` (k, 2) against the item buffer ``items``
    (``ends``: the projected points the edges index, when not the mesh's vertices)."""
    if len(edges) == 0:
        empty = np.zeros(0, np.int64)
        return Runs(empty, empty.astype(np.float64), empty.astype(np.float64), empty.astype(bool))
    return runs_from_states(*sample_states(screen, edges, edge_faces, items, scale, step=step, ends=ends))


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

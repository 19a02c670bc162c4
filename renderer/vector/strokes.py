"""Stroke styles along chained polylines: the outlines PNG and SVG both draw.

A styled line type's visible polylines (output pixels, NDC depth) are densified to
``STEP`` pixels, then, in flat arrays over every polyline at once:

- ``sketch``: ``passes`` copies, each offset across the stroke by deterministic noise of the
  arc length, ``amplitude × Σ_k sin(2π f_k s / wavelength + φ_k) / 3``, phases from ``seed``;
- ``dash``: points whose arc length falls in an "off" part of the pattern are dropped, the
  rest split into pieces;
- width: ``width × depth × taper``: ``depth`` linear from ``near`` to ``far`` between the
  mesh's nearest and farthest NDC depths; ``taper`` ``min(1, s / start, (L - s) / end)`` on
  open strokes (``s`` arc length, ``L`` the stroke's length, before dashing);
- outline: each point offset by half its width either side along its normal; caps ``round``
  (a half disc), ``square`` (half a width past the end) or ``butt``.

:class:`Outlines` holds the pieces and makes, when asked, their closed outlines (SVG
``<path>``, filled) or the same area as triangles (PNG): the quads between consecutive
offset points and the cap fans.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from api_schemas.lines import StrokeStyle
from renderer.vector.polylines import Polylines, simplify

STEP = 1.0  # output pixels between points of a styled stroke
OUTLINE_TOLERANCE = 0.05  # output pixels: the written outlines are simplified this far
CAP_STEPS = 8  # segments of a round cap's half circle
MIN_PIECE = 1e-3  # pixels: shorter pieces are dropped
NOISE_FREQUENCIES = (1.0, 2.1, 4.3)  # waves per wavelength of the sketch noise's octaves

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class Outlines:
    """Styled strokes: ``centre`` the pieces' centre lines with ``width`` (N,) per point, in
    ``caps``; ``constant``: every width equal (SVG may write strokes).

    What each output draws of them is made on first use: ``outline`` their closed outlines
    (SVG, simplified unless ``constant``), ``triangles`` (t, 3, 2) float64 pixels covering
    the same area (PNG). Each output pays only for what it draws.
    """

    centre: Polylines
    width: Floats
    caps: str
    constant: bool

    @cached_property
    def _sides(self) -> Sides:
        return sides_of(self.centre, self.width, self.caps)

    @cached_property
    def outline(self) -> Polylines:
        if len(self.centre) == 0:
            return Polylines.empty()
        rings = outline_of(self._sides, self.caps)
        # what the SVG writes: points every STEP along both sides, most of them on straight runs
        return rings if self.constant else simplify(rings, OUTLINE_TOLERANCE)

    @cached_property
    def triangles(self) -> Floats:
        if len(self.centre) == 0:
            return np.zeros((0, 3, 2))
        return triangles_of(self._sides, self.caps)


def style_strokes(lines: Polylines, style: StrokeStyle, width: float, depth_range: tuple[float, float]) -> Outlines:
    """The outlines of ``lines`` drawn in ``style`` at ``width`` pixels; ``depth_range``: the
    mesh's nearest and farthest NDC depths (``thickness_by_depth``)."""
    constant = style.taper is None and style.thickness_by_depth is None
    if len(lines) == 0:
        return Outlines(Polylines.empty(), np.zeros(0), style.caps, constant)
    p, owner = densify(lines, STEP)
    s, length = arc_length(p, owner, len(lines))
    closed = lines.closed[owner]
    if style.sketch is not None:
        p, owner, s, closed = sketch(p, owner, s, closed, style.sketch.amplitude, style.sketch.wavelength,
                                     style.sketch.passes, style.sketch.seed, len(lines))
        length = np.tile(length, style.sketch.passes)
    w = np.full(len(p), float(width))
    if style.thickness_by_depth is not None:
        lo, hi = depth_range
        t = np.clip((p[:, 2] - lo) / (hi - lo), 0.0, 1.0) if hi > lo else np.zeros(len(p))
        d = style.thickness_by_depth
        w *= d.near + (d.far - d.near) * t
    if style.taper is not None:
        w *= taper(s, length[owner], closed, style.taper.start, style.taper.end)
    keep = np.ones(len(p), bool) if style.dash is None else dash_on(s, style.dash)
    piece = pieces(owner, keep)
    p, w, piece = p[keep], w[keep], piece[keep]
    sizes = np.bincount(piece, minlength=int(piece.max()) + 1 if len(piece) else 0)
    # a piece needs two points and a length: a zero-length one has no direction, so no caps
    # in the triangles, where an SVG viewer would draw its caps as a dot
    step = np.r_[0.0, np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1)]
    step[np.r_[True, piece[1:] != piece[:-1]]] = 0.0
    ok = (sizes >= 2) & (np.bincount(piece, weights=step, minlength=len(sizes)) > MIN_PIECE)
    keep2 = ok[piece]
    p, w, piece = p[keep2], w[keep2], np.cumsum(ok)[piece[keep2]] - 1
    sizes = sizes[ok]
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    whole = style.dash is None and style.taper is None
    is_closed = np.zeros(len(sizes), bool) if not whole or len(sizes) == 0 else closed_pieces(p, offsets)
    return Outlines(Polylines(p, offsets, is_closed), w, style.caps, constant)


def densify(lines: Polylines, step: float) -> tuple[Floats, Ints]:
    """Points every ``step`` pixels or less along each polyline (its own points kept), and the
    polyline of each point."""
    if len(lines) == 0:
        return np.zeros((0, 3)), np.zeros(0, np.int64)
    p = lines.points
    owner = lines.owner()
    last = np.zeros(len(p), bool)
    last[lines.offsets[1:] - 1] = True
    seg = np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1)
    n = np.where(last[:-1], 1, np.maximum(1, np.ceil(seg / step)).astype(np.int64))
    n = np.append(n, 1)  # the final point of the last polyline
    i = np.repeat(np.arange(len(p)), n)
    k = np.arange(len(i)) - np.repeat(np.cumsum(n) - n, n)
    nxt = np.minimum(i + 1, len(p) - 1)
    t = np.where(last[i], 0.0, k / n[i])
    out = p[i] + (p[nxt] - p[i]) * t[:, None]
    return out, owner[i]


def arc_length(p: Floats, owner: Ints, count: int) -> tuple[Floats, Floats]:
    """(N,) arc length of each point from its polyline's start, and (count,) each length."""
    d = np.r_[0.0, np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1)]
    d[np.r_[True, owner[1:] != owner[:-1]]] = 0.0
    total = np.cumsum(d)
    start = np.r_[0, np.flatnonzero(owner[1:] != owner[:-1]) + 1]
    s = total - np.repeat(total[start], np.diff(np.r_[start, len(p)]))
    length = np.zeros(count)
    length[owner[np.r_[start[1:] - 1, len(p) - 1]]] = s[np.r_[start[1:] - 1, len(p) - 1]]
    return s, length


def normals(p: Floats, owner: Ints) -> Floats:
    """(N, 2) unit normals (left of the direction of travel), from central differences."""
    prev = np.r_[0, np.arange(len(p) - 1)]
    nxt = np.r_[np.arange(1, len(p)), len(p) - 1]
    prev = np.where(owner[prev] == owner, prev, np.arange(len(p)))
    nxt = np.where(owner[nxt] == owner, nxt, np.arange(len(p)))
    t = p[nxt, :2] - p[prev, :2]
    # where the polyline turns back on itself the central difference vanishes: the incoming
    # segment's direction (the outgoing one at a start) keeps the width there
    here = np.arange(len(p))
    incoming = p[here, :2] - p[prev, :2]
    incoming = np.where((prev == here)[:, None], p[nxt, :2] - p[here, :2], incoming)
    turned = np.linalg.norm(t, axis=1) < 0.5 * np.linalg.norm(incoming, axis=1)
    t = np.where(turned[:, None], incoming, t)
    norm = np.linalg.norm(t, axis=1, keepdims=True)
    t = t / np.where(norm > 0, norm, 1.0)
    return np.stack([t[:, 1], -t[:, 0]], axis=1)  # y down: (ty, -tx) is the left side


def sketch(p: Floats, owner: Ints, s: Floats, closed: NDArray[np.bool_], amplitude: float, wavelength: float,
           passes: int, seed: int, count: int) -> tuple[Floats, Ints, Floats, NDArray[np.bool_]]:
    """``passes`` noisy copies of the points (see module docstring); owners renumbered
    ``pass × count + polyline``."""
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0, 2 * np.pi, size=(passes, len(NOISE_FREQUENCIES)))
    n = normals(p, owner)
    out_p, out_o = [], []
    for k in range(passes):  # a few passes, each vectorised over every point
        u = 2 * np.pi * s / wavelength
        noise = sum(np.sin(f * u + phase[k, j] + owner * 1.7) for j, f in enumerate(NOISE_FREQUENCIES))
        q = p.copy()
        q[:, :2] += n * (amplitude * np.asarray(noise) / len(NOISE_FREQUENCIES))[:, None]
        out_p.append(q)
        out_o.append(owner + k * count)
    return np.vstack(out_p), np.concatenate(out_o), np.tile(s, passes), np.tile(closed, passes)


def taper(s: Floats, length: Floats, closed: NDArray[np.bool_], start: float, end: float) -> Floats:
    """(N,) width factor: 0 at an open stroke's ends, 1 past ``start`` / before ``end`` px."""
    a = np.clip(s / start, 0.0, 1.0) if start > 0 else np.ones(len(s))
    b = np.clip((length - s) / end, 0.0, 1.0) if end > 0 else np.ones(len(s))
    out: Floats = np.where(closed, 1.0, np.minimum(a, b))
    return out


def dash_on(s: Floats, pattern: list[float]) -> NDArray[np.bool_]:
    """(N,) bool: the point's arc length falls in an "on" part of ``pattern`` (repeated; an odd
    pattern is doubled, as SVG's ``stroke-dasharray``)."""
    pat = np.asarray(pattern * (2 if len(pattern) % 2 else 1), np.float64)
    ends = np.cumsum(pat)
    phase = np.mod(s, ends[-1])
    on: NDArray[np.bool_] = np.searchsorted(ends, phase, side="right") % 2 == 0
    return on


def pieces(owner: Ints, keep: NDArray[np.bool_]) -> Ints:
    """(N,) piece id: runs of kept points of one polyline."""
    start = np.r_[True, (owner[1:] != owner[:-1]) | (keep[1:] != keep[:-1])]
    piece: Ints = np.cumsum(start) - 1
    return piece


def closed_pieces(p: Floats, offsets: Ints) -> NDArray[np.bool_]:
    """Pieces whose last point repeats their first (closed loops, undashed, untapered)."""
    first, last = p[offsets[:-1], :2], p[offsets[1:] - 1, :2]
    closed: NDArray[np.bool_] = np.linalg.norm(first - last, axis=1) < 1e-6
    return closed


@dataclass(frozen=True, eq=False)
class Sides:
    """Both sides of the k pieces of N points of ``Outlines.centre``: ``p`` (N, 2) the centre
    points, ``owner`` (N,) their piece, ``sizes`` (k,) points per piece; ``left``, ``right``
    (N, 2) the points offset by half their width along their normal (pushed half a width past
    open ends for ``square`` caps); ``first``, ``last`` (k,) each piece's end points;
    ``open_`` (k,) bool; ``cap_end``, ``cap_start`` (k, CAP_STEPS + 1, 2) the half circles
    around each end, left to right (end) and right to left (start)."""

    p: Floats
    owner: Ints
    sizes: Ints
    left: Floats
    right: Floats
    first: Ints
    last: Ints
    open_: NDArray[np.bool_]
    cap_end: Floats
    cap_start: Floats


def sides_of(centre: Polylines, w: Floats, caps: str) -> Sides:
    """The :class:`Sides` of ``centre`` (at least one piece) at widths ``w`` (N,)."""
    p = centre.points[:, :2]
    owner = centre.owner()
    n = normals(centre.points, owner)
    half = (w / 2)[:, None]
    left, right = p + n * half, p - n * half
    first, last = centre.offsets[:-1], centre.offsets[1:] - 1
    tangent_end = -np.stack([n[last, 1], -n[last, 0]], axis=1)  # direction of travel at the end
    tangent_start = -np.stack([n[first, 1], -n[first, 0]], axis=1)
    open_ = ~centre.closed
    if caps == "square":  # the ends pushed half a width outward
        left[last] += np.where(open_[:, None], tangent_end * half[last], 0)
        right[last] += np.where(open_[:, None], tangent_end * half[last], 0)
        left[first] -= np.where(open_[:, None], tangent_start * half[first], 0)
        right[first] -= np.where(open_[:, None], tangent_start * half[first], 0)
    # round caps: half circles from left to right around each open end
    ang = np.linspace(0, np.pi, CAP_STEPS + 1)
    cap_end = _half_circle(p[last], n[last], half[last, 0], ang)  # (k, steps + 1, 2), left -> right
    cap_start = _half_circle(p[first], -n[first], half[first, 0], ang)  # right -> left
    return Sides(p, owner, centre.sizes, left, right, first, last, open_, cap_end, cap_start)


def triangles_of(sides: Sides, caps: str) -> Floats:
    """(t, 3, 2) float64: the quads between consecutive points of each piece and, for
    ``round`` caps, the fans of its open ends' half circles."""
    owner, left, right = sides.owner, sides.left, sides.right
    inner = np.flatnonzero(np.r_[owner[1:] == owner[:-1], False])
    quads = np.stack([left[inner], left[inner + 1], right[inner + 1], left[inner],
                      right[inner + 1], right[inner]], axis=1).reshape(-1, 3, 2)
    fans = np.zeros((0, 3, 2))
    if caps == "round":
        rows = np.flatnonzero(sides.open_)
        fan = []
        for cap, centre_pt in ((sides.cap_end[rows], sides.p[sides.last][rows]),
                               (sides.cap_start[rows], sides.p[sides.first][rows])):
            c = np.broadcast_to(centre_pt[:, None, :], cap[:, :-1].shape)
            fan.append(np.stack([c, cap[:, :-1], cap[:, 1:]], axis=2).reshape(-1, 3, 2))
        fans = np.concatenate(fan)
    triangles: Floats = np.concatenate([quads, fans])
    return triangles


def outline_of(sides: Sides, caps: str) -> Polylines:
    """Closed outlines: left side forward, end cap, right side backward, start cap."""
    first, open_, sizes = sides.first, sides.open_, sides.sizes
    cap_n = CAP_STEPS - 1 if caps == "round" else 0
    count = np.where(open_, 2 * sizes + 2 * cap_n, 2 * sizes)
    out_off = np.concatenate([[0], np.cumsum(count + 1)]).astype(np.int64)  # + 1: the closing point
    pts = np.zeros((int(out_off[-1]), 3))
    idx = np.arange(len(sides.p))
    rank = idx - np.repeat(first, sizes)
    base = np.repeat(out_off[:-1], sizes)
    pts[base + rank, :2] = sides.left
    end_cap_at = out_off[:-1] + sizes
    back = base + np.repeat(sizes + np.where(open_, cap_n, 0), sizes) + (np.repeat(sizes, sizes) - 1 - rank)
    pts[back, :2] = sides.right
    if cap_n:
        k = np.arange(cap_n)
        rows = np.flatnonzero(open_)
        pts[(end_cap_at[rows, None] + k[None, :]).ravel(), :2] = sides.cap_end[rows, 1:-1].reshape(-1, 2)
        start_cap_at = out_off[:-1] + 2 * sizes + cap_n
        pts[(start_cap_at[rows, None] + k[None, :]).ravel(), :2] = sides.cap_start[rows, 1:-1].reshape(-1, 2)
    pts[out_off[1:] - 1] = pts[out_off[:-1]]  # close each outline
    return Polylines(pts, out_off, np.ones(len(sizes), bool))


def _half_circle(centre: Floats, normal: Floats, radius: Floats, ang: Floats) -> Floats:
    """(k, m, 2) points from ``centre + normal r`` around the forward side to ``centre - normal r``."""
    forward = np.stack([-normal[:, 1], normal[:, 0]], axis=1)  # normal rotated: the way out
    c, s = np.cos(ang)[None, :, None], np.sin(ang)[None, :, None]
    out: Floats = centre[:, None, :] + radius[:, None, None] * (c * normal[:, None, :] + s * forward[:, None, :])
    return out

"""The polygon-offset wireframe in one pass where a face holds its edges (issue 17, item 2).

The two-pass method fills the surface pushed back, then draws every edge as an antialiased
quad (``lines.geom``) over it, depth-tested. Where both faces of an edge face the same way,
each half of that quad lies over one of the two faces: the fill can ink it itself, each
face its own half, with the quad's own coverage (``shaders/include/wire_edges.glsl``) and
the same "over" blend, where that face is the one the pixel shows. Only the edges that
lack a face on some side — silhouettes (a front and a back face), boundaries, non-manifold
edges — still need their quads: the line pass draws those, as before.

What differs from the two-pass render, by design (``tests/renderer/raster/
test_wire_edges.py`` bounds it): a pixel takes the ink of the face it shows — its own sides,
and at each corner the round caps of the other inked edges at that vertex, each at the
corner's distance (the nearest any edge through the corner can be) — not of the other
faces' sides reaching into it beside a narrow corner, nor of a line whose half lies over
another surface where two surfaces cross: there it is lighter; a cap the two
passes lost to the depth test (their quad's depth runs on past the vertex, behind a steep
face) it keeps, a little darker; and the blend of a pixel's sides is rounded once, not
once per quad.

Used at AA 1 (no MSAA, no supersampling) for lines up to :data:`MAX_WIDTH` px over a
plain lit fill, with no halo; everything else keeps the two passes
(:func:`folds_wireframe`). The fill stays pushed back by the polygon offset, so the quads
drawn after it, and the hidden lines, meet the same depth buffer as before.
"""

from __future__ import annotations

import dataclasses
import weakref
from dataclasses import dataclass

import moderngl
import numpy as np
from numpy.typing import NDArray

from api_schemas.fill import FlatFill, GoochFill, LambertFill, ToonFill
from renderer.gl.shaders import uniform
from renderer.plan import FramePlan, Ink, LinePlan
from renderer.prepared import PreparedMesh
from renderer.raster.target import PassTarget
from renderer.silhouettes import front_facing
from renderer.types import Edges

# Widest wireframe (framebuffer pixels) inked by the fill: a line's reach past an edge,
# half its width + 1/2 px, must stay within the faces beside the edge for its two halves
# to be the fill's; wider lines spill over more faces than the two that draw them.
MAX_WIDTH = 1.5
_ROW = 4096  # texels per row of the per-face sides texture
_LIT = (FlatFill, LambertFill, ToonFill, GoochFill)


@dataclass(frozen=True, eq=False)
class WireSides:
    """One frame's split of the wireframe: ``sides`` (f, 4) uint8 per face: bit s of the
    first set where the face inks its side s (corners s, s + 1 mod 3) in the fill, then per
    corner the other inked edges at its vertex; ``quads``: the edges the line pass still
    draws, in the order of the mesh's edges; ``ink``: the wireframe's ink."""

    sides: NDArray[np.uint8]
    quads: Edges
    ink: Ink


@dataclass(frozen=True, eq=False)
class _Shared:
    """Per mesh, view-independent: the edges that are not manifold (``singular``, (k,)
    bool), the manifold ones' rows of ``features.edges`` (FacingTest's order), the edges at
    each vertex (``degree``) and the faces' corners as contiguous columns."""

    singular: NDArray[np.bool_]
    manifold: NDArray[np.int32]
    degree: NDArray[np.int32]
    corners: tuple[NDArray[np.int32], ...]


_SHARED: weakref.WeakKeyDictionary[PreparedMesh, _Shared] = weakref.WeakKeyDictionary()


def _shared(prepared: PreparedMesh) -> _Shared:
    shared = _SHARED.get(prepared)
    if shared is None:
        features = prepared.features
        two = features.edge_face_count == 2
        degree = np.bincount(features.edges.ravel(), minlength=len(prepared.mesh.vertices)).astype(np.int32)
        corners = tuple(np.ascontiguousarray(prepared.mesh.faces[:, c], dtype=np.int32) for c in range(3))
        shared = _SHARED[prepared] = _Shared(~two, np.flatnonzero(two).astype(np.int32), degree, corners)
    return shared


def wire_line(plan: FramePlan) -> LinePlan | None:
    """The wireframe's line plan, if the line pass draws it."""
    for line in plan.lines:
        if line.kind == "wireframe" and line.by_lines and line.stroke is None and line.points is None:
            return line
    return None


def folds_wireframe(t: PassTarget, plan: FramePlan, carried: bool) -> bool:
    """Whether this frame's polygon-offset wireframe is inked by the fill (see the module):
    one sample per pixel, a plain lit fill writing depth (no asset colors; ``carried``: the
    fill carries a silhouette, which it then does alone), no halo, lines up to
    :data:`MAX_WIDTH` px."""
    surface = plan.surface
    line = wire_line(plan)
    return (line is not None and t.samples == 0 and t.scale == 1 and line.ink.width <= MAX_WIDTH
            and surface.method == "fill" and surface.writes_depth and not surface.asset
            and isinstance(surface.fill, _LIT) and plan.halo is None and not carried)


def split_wireframe(prepared: PreparedMesh, plan: FramePlan) -> WireSides:
    """The fill's sides and the line pass's quads of this frame's wireframe. An edge keeps
    its quad where its two faces do not hold its two halves: not manifold, or a silhouette
    (the faces face opposite ways); each face inks its other sides, and per corner counts
    the inked edges at its vertex that are not its own sides (their round caps,
    ``wire_edges.glsl``)."""
    line = wire_line(plan)
    assert line is not None
    shared = _shared(prepared)
    test = prepared.facing
    features = prepared.features
    facing = front_facing(features, prepared.centroids, plan.view, test)
    quad = shared.singular.copy()
    quad[shared.manifold[np.take(facing, test.face0) != np.take(facing, test.face1)]] = True
    quads = features.edges[quad]
    inked = ~np.take(quad, features.face_sides)  # (f, 3): side s from corner s to s + 1
    bits = inked.view(np.uint8)
    at_vertex = shared.degree - np.bincount(quads.ravel(), minlength=len(shared.degree)).astype(np.int32)
    texels = np.empty((len(facing), 4), np.uint8)
    texels[:, 0] = bits[:, 0] | (bits[:, 1] << 1) | (bits[:, 2] << 2)
    for c in range(3):  # corner c: the inked edges at its vertex but its sides c and c - 1
        fans = np.take(at_vertex, shared.corners[c]) - bits[:, c] - bits[:, c - 1]
        texels[:, 1 + c] = np.minimum(fans, 255)
    return WireSides(texels, quads, line.ink)


def quad_lines(plan: FramePlan, split: WireSides) -> tuple[LinePlan, ...]:
    """``plan.lines`` with the wireframe cut to the edges the fill does not ink."""
    return tuple(dataclasses.replace(line, edges=split.quads, cache_key=None) if line is wire_line(plan) else line
                 for line in plan.lines)


def bind_wire_sides(ctx: moderngl.Context, program: moderngl.Program, split: WireSides) -> list[moderngl.Texture]:
    """Upload the per-face sides and set the ink on ``program`` (a ``fill_*_edges``
    program); returns the texture, to release after drawing."""
    faces = len(split.sides)
    rows = max(1, -(-faces // _ROW))
    data = np.zeros((rows * _ROW, 4), np.uint8)
    data[:faces] = split.sides
    tex = ctx.texture((_ROW, rows), 4, data.tobytes(), dtype="u1")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    tex.use(location=3)
    uniform(program, "u_wire_sides").value = 3
    uniform(program, "u_wire_color").value = split.ink.rgba
    uniform(program, "u_wire_width").value = split.ink.width
    return [tex]

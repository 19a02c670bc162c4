"""The polygon-offset wireframe in one pass where a face holds its edges (issue 17, item 2).

The two-pass method fills the surface pushed back, then draws every edge as an antialiased
quad (``lines.geom``) over it, depth-tested. Where both faces of an edge face the same way,
each half of that quad lies over one of the two faces: the fill can ink it itself, each
face its own half, with the quad's own coverage (``shaders/include/wire_edges.glsl``) and
the same "over" blend, where that face is the one the pixel shows. Only the edges that
lack a face on some side — silhouettes (a front and a back face), boundaries, non-manifold
edges — still need their quads: the line pass draws those, as before.

What differs from the two-pass render, by design (``tests/renderer/raster/
test_wire_edges.py`` bounds it): a pixel takes the ink of the sides of the face it shows,
not of another face's sides reaching into it — the round caps of the other edges at a
shared vertex and the edges of neighbouring faces thinner than the line's reach (1 px);
and the blend of a pixel's sides is rounded once, not once per quad.

Used at AA 1 (no MSAA, no supersampling) for lines up to :data:`MAX_WIDTH` px over a
plain lit fill, with no halo; everything else keeps the two passes
(:func:`folds_wireframe`).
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
    """One frame's split of the wireframe: ``sides`` (f,) uint8, bit s set where face f inks
    its side s (corners s, s + 1 mod 3) in the fill; ``quads``: the edges the line pass
    still draws, in the order of the mesh's edges; ``ink``: the wireframe's ink."""

    sides: NDArray[np.uint8]
    quads: Edges
    ink: Ink


@dataclass(frozen=True, eq=False)
class _Shared:
    """Per mesh, view-independent: each side's face across (``f``, one past the last face,
    where the side's edge is not manifold: never inked), the rows of ``features.edges``
    of the edges that are not manifold and of the manifold ones, in order."""

    across: NDArray[np.int32]  # (f, 3)
    singular: NDArray[np.intp]  # rows of the edges with one face or more than two
    manifold: NDArray[np.intp]  # rows of the manifold edges (FacingTest.face0/face1 order)


_SHARED: weakref.WeakKeyDictionary[PreparedMesh, _Shared] = weakref.WeakKeyDictionary()


def _shared(prepared: PreparedMesh) -> _Shared:
    shared = _SHARED.get(prepared)
    if shared is None:
        two = prepared.features.edge_face_count == 2
        across = np.where(two[prepared.sides], prepared.face_neighbours, len(prepared.sides)).astype(np.int32)
        shared = _SHARED[prepared] = _Shared(across, np.flatnonzero(~two), np.flatnonzero(two))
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
    """The fill's sides and the line pass's quads of this frame's wireframe: a side is
    inked by its face where the face across faces the same way (both halves of the edge's
    quad lie over the edge's own faces); the other edges keep their quads."""
    line = wire_line(plan)
    assert line is not None
    shared = _shared(prepared)
    test = prepared.facing
    facing = front_facing(prepared.features, prepared.centroids, plan.view, test)
    ext = np.empty(len(facing) + 1, np.uint8)  # 2 past the end: the sides of singular edges
    ext[:-1] = facing
    ext[-1] = 2
    same = (np.take(ext, shared.across) == ext[:-1, None]).view(np.uint8)
    sides = same[:, 0] | (same[:, 1] << 1) | (same[:, 2] << 2)
    contour = shared.manifold[np.take(facing, test.face0) != np.take(facing, test.face1)]
    rows = np.sort(np.concatenate([shared.singular, contour]))
    return WireSides(sides, np.take(prepared.features.edges, rows, axis=0), line.ink)


def quad_lines(plan: FramePlan, split: WireSides) -> tuple[LinePlan, ...]:
    """``plan.lines`` with the wireframe cut to the edges the fill does not ink."""
    return tuple(dataclasses.replace(line, edges=split.quads, cache_key=None) if line is wire_line(plan) else line
                 for line in plan.lines)


def bind_wire_sides(ctx: moderngl.Context, program: moderngl.Program, split: WireSides) -> list[moderngl.Texture]:
    """Upload the per-face sides and set the ink on ``program`` (a ``fill_*_edges``
    program); returns the texture, to release after drawing."""
    faces = len(split.sides)
    rows = max(1, -(-faces // _ROW))
    data = np.zeros(rows * _ROW, np.uint8)
    data[:faces] = split.sides
    tex = ctx.texture((_ROW, rows), 1, data.tobytes(), dtype="u1")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    tex.use(location=3)
    uniform(program, "u_wire_sides").value = 3
    uniform(program, "u_wire_color").value = split.ink.rgba
    uniform(program, "u_wire_width").value = split.ink.width
    return [tex]

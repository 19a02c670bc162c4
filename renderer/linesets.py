"""Which edges each enabled line type draws for one request and view."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from api_schemas.lines import Lines, LineStyle, Smooth
from renderer.camera import View
from renderer.contours import light_contour, smooth_contour
from renderer.prepared import PreparedMesh
from renderer.segments import Segments
from renderer.silhouettes import silhouette_edges
from renderer.types import Edges, Points

CONTOUR_PULL = 1.0  # mean edge lengths the smooth contour is moved toward the eye (contours.py)

LineKind = Literal["wireframe", "crease", "boundary", "material_boundary", "intersection", "light_contour",
                   "silhouette"]


@dataclass(frozen=True, eq=False)
class LineSet:
    kind: LineKind
    style: LineStyle
    edges: Edges  # (k, 2) int32 vertex ids
    cache_key: tuple[object, ...] | None = None  # set when the edges do not depend on the view
    points: Points | None = None  # (n, 3) float32 the edges index; None: the mesh's vertices
    faces: NDArray[np.int32] | None = None  # (k, 2) own faces per edge; None: the mesh edge's

    @staticmethod
    def of(kind: LineKind, style: LineStyle, segments: Segments,
           cache_key: tuple[object, ...] | None = None) -> LineSet:
        """A line type drawn along ``segments`` (points of their own, not mesh vertices)."""
        return LineSet(kind, style, segments.edges, cache_key, segments.points, segments.faces)


def line_sets(prepared: PreparedMesh, lines: Lines, view: View, light: NDArray[np.float32], *,
              silhouette: LineStyle | None) -> list[LineSet]:
    """The enabled edge-based line types, in drawing order (silhouettes last, on top).

    ``light``: (3,) unit direction toward the light, view space (the light contour's).
    ``silhouette``: the style of the object-space silhouette edges, or None for none (the
    plan decides: the raster silhouette methods other than ``object_space`` are passes of
    their own, the vector drawing always takes the edges). Wireframe edges are listed
    whatever the method, for hidden-line styles, halos and SVG; the raster ``stencil`` and
    ``texture`` methods draw the visible ones themselves.
    """
    features = prepared.features
    out: list[LineSet] = []
    if lines.wireframe.enabled:
        out.append(LineSet("wireframe", lines.wireframe, features.edges, ("wireframe",)))
    if lines.crease.enabled:
        angle = lines.crease.angle
        out.append(LineSet("crease", lines.crease, prepared.crease_edges(angle), ("crease", angle)))
    if lines.boundary.enabled:
        out.append(LineSet("boundary", lines.boundary, prepared.boundary_edges, ("boundary",)))
    if lines.material_boundary.enabled:
        out.append(LineSet("material_boundary", lines.material_boundary, prepared.material_boundary,
                           ("material_boundary",)))
    if lines.intersection.enabled:
        out.append(LineSet.of("intersection", lines.intersection, prepared.intersections, ("intersection",)))
    if lines.light_contour.enabled:
        world = view.view[:3, :3].T @ light.astype(np.float64)  # the view's rotation is orthonormal
        terminator = light_contour(prepared.mesh.vertices, features, prepared.sides, world, prepared.mesh.faces)
        out.append(LineSet.of("light_contour", lines.light_contour, terminator))
    if isinstance(silhouette, Smooth):
        contour = smooth_contour(prepared.mesh.vertices, features, prepared.sides, view,
                                 CONTOUR_PULL * prepared.edge_length, prepared.mesh.faces)
        out.append(LineSet.of("silhouette", silhouette, contour))
    elif silhouette is not None:
        out.append(LineSet("silhouette", silhouette, silhouette_edges(features, prepared.centroids, view,
                                                                     test=prepared.facing)))
    return out

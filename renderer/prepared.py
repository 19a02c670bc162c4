"""A mesh made ready to render: parsed, its features computed, cached by content hash."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]

from renderer.features import MeshFeatures, compute_features, crease_edges, material_boundary_edges
from renderer.intersections import intersection_segments
from renderer.mesh import Mesh
from renderer.segments import Segments
from renderer.silhouettes import FacingTest
from renderer.smoothing import diffuse_normals
from renderer.triangles import BLOCK
from renderer.types import Edges, Points

CREASE_ANGLES_KEPT = 4


@dataclass(frozen=True, eq=False)
class PreparedMesh:
    """Everything per mesh that no request changes."""

    mesh: Mesh
    features: MeshFeatures
    centroids: Points  # (f, 3) float32 face centroids, for per-face view vectors
    center: np.ndarray  # (3,) float64 bounding-sphere center
    radius: float
    manifold: tuple[Edges, np.ndarray]  # manifold edges (k, 2) and their two faces (k, 2)
    material_boundary: Edges  # (k, 2) edges between materials or parts, view independent
    has_colors: bool  # the asset has colors of its own (what fill.source = auto uses)
    closed_outward: bool = False  # closed, consistently wound outward: see is_closed_outward
    _smoothed: dict[int, np.ndarray] = field(default_factory=dict, repr=False)

    def shading_normals(self, smoothing: int) -> np.ndarray:
        """(f, 3, 3) float32 corner normals of the fill: the crease-split ones for 0, else the
        vertex normals after ``smoothing`` diffusion steps (computed once per level)."""
        if smoothing <= 0:
            return self.features.corner_normals
        normals = self._smoothed.get(smoothing)
        if normals is None:
            vertex = diffuse_normals(self.features, self.mesh.faces, smoothing)
            normals = self._smoothed[smoothing] = vertex[self.mesh.faces]
        return normals

    def crease_edges(self, angle_deg: float) -> Edges:
        """:func:`renderer.features.crease_edges` of ``angle_deg``, read-only, kept for the
        last ``CREASE_ANGLES_KEPT`` angles (a styled PNG plans its frame twice, raster and
        vector; a slider over the angle must not pile them up)."""
        kept = self._creases
        edges = kept.pop(angle_deg, None)
        if edges is None:
            edges = crease_edges(self.features, angle_deg)
            edges.flags.writeable = False
            while len(kept) >= CREASE_ANGLES_KEPT:
                kept.pop(next(iter(kept)))
        kept[angle_deg] = edges  # the most recent last
        return edges

    @cached_property
    def _creases(self) -> dict[float, Edges]:
        """The kept crease sets by angle, oldest first (a per-process cache, not a field)."""
        return {}

    @cached_property
    def boundary_edges(self) -> Edges:
        """:attr:`MeshFeatures.boundary_edges`, read-only, made once."""
        edges = self.features.boundary_edges
        edges.flags.writeable = False
        return edges

    @staticmethod
    def build(mesh: Mesh) -> PreparedMesh:
        center, radius = mesh.bounding_sphere()
        centroids = face_centroids(mesh)
        features = compute_features(mesh)
        mask = features.edge_face_count == 2
        manifold = (features.edges[mask], features.edge_faces[mask])
        boundary = material_boundary_edges(features, mesh.face_material, mesh.face_part)
        return PreparedMesh(mesh, features, centroids, center, radius, manifold, boundary, has_colors(mesh),
                            is_closed_outward(mesh, features, centroids, center))

    @property
    def sides(self) -> NDArray[np.int32]:
        """(f, 3) int32: each face's edges as rows of ``features.edges`` (made with them)."""
        return self.features.face_sides

    @cached_property
    def face_neighbours(self) -> NDArray[np.int32]:
        """(f, 3) int32: the face across each of a face's edges, -1 where none (a boundary;
        one of the others at a non-manifold edge). Made on first use, by the SVG visibility where
        the item buffer resolves the faces (not on meshes of faces about a pixel or smaller)."""
        across = self.features.edge_faces[self.sides]  # (f, 3, 2): the faces of each side
        own = np.arange(len(across), dtype=np.int32)[:, None]
        out: NDArray[np.int32] = np.where(across[..., 0] == own, across[..., 1], across[..., 0])
        return out

    @cached_property
    def intersections(self) -> Segments:
        """Where the mesh's surfaces cross (made on first use, kept with the mesh)."""
        f = self.features
        return intersection_segments(self.mesh.vertices, self.mesh.faces, f.face_normals, f.edge_faces)

    @cached_property
    def facing(self) -> FacingTest:
        """The per-frame front-facing and silhouette test's view-independent part (made on
        first use, by the object-space silhouettes)."""
        return FacingTest.of(self.features, self.centroids, self.manifold)

    @cached_property
    def bounds(self) -> np.ndarray:
        """(2, 3) float64 :attr:`Mesh.bounds`, made once (the SVG's item buffer box, per render)."""
        return self.mesh.bounds

    @cached_property
    def edge_length(self) -> float:
        """Mean edge length, mesh units (made on first use)."""
        e = self.features.edges
        v = self.mesh.vertices
        return float(np.linalg.norm(v[e[:, 1]] - v[e[:, 0]], axis=1).mean()) if len(e) else 0.0


def face_centroids(mesh: Mesh) -> Points:
    """(f, 3) float32 ``(a + b + c) / 3`` per face: the bits of ``vertices[faces].mean(axis=1)``
    (float32 sums in corner order, then / 3) from contiguous columns, without the (f, 3, 3)
    gather."""
    out = np.empty((len(mesh.faces), 3), dtype=np.float32)
    columns = [np.ascontiguousarray(mesh.vertices[:, i]) for i in range(3)]
    for start in range(0, len(mesh.faces), BLOCK):  # blocks: small temporaries, reused
        block = mesh.faces[start:start + BLOCK]
        corners = [np.ascontiguousarray(block[:, k]) for k in range(3)]
        for i, column in enumerate(columns):
            out[start:start + BLOCK, i] = (np.take(column, corners[0]) + np.take(column, corners[1])
                                           + np.take(column, corners[2])) / 3
    return out


def has_colors(mesh: Mesh) -> bool:
    """Vertex colors, a texture, or a material whose base color is not white."""
    return mesh.corner_color is not None or any(
        m.texture is not None or m.base_color != (1.0, 1.0, 1.0, 1.0) for m in mesh.materials)



def is_closed_outward(mesh: Mesh, features: MeshFeatures, centroids: Points, center: np.ndarray) -> bool:
    """Whether the surface is closed (every edge on exactly two faces), consistently wound
    (each edge run one way by one face, the other way by the other) and wound outward
    (positive volume, by the divergence theorem over the faces, for each connected piece: a
    piece wound inward beside an outward one shows its back faces): then, seen from outside,
    every back face lies behind a front face of its piece, and an opaque fill may cull back
    faces. 1-D gathers and one connected-components pass over the face graph."""
    if len(features.edges) == 0 or not bool((features.edge_face_count == 2).all()):
        return False
    columns = [np.ascontiguousarray(mesh.faces[:, k]) for k in range(3)]
    v0, v1 = features.edges[:, 0], features.edges[:, 1]
    forward = []
    for side in (0, 1):  # does each of the edge's two faces run v0 -> v1?
        a, b, c = (column[features.edge_faces[:, side]] for column in columns)
        forward.append(((a == v0) & (b == v1)) | ((b == v0) & (c == v1)) | ((c == v0) & (a == v1)))
    if not bool((forward[0] != forward[1]).all()):
        return False
    reach = np.einsum("ij,ij->i", features.face_normals, centroids - center.astype(np.float32))
    volume = features.face_areas.astype(np.float64) * reach.astype(np.float64)
    faces = len(mesh.faces)
    pairs = features.edge_faces
    graph = coo_matrix((np.ones(len(pairs), dtype=np.int8), (pairs[:, 0], pairs[:, 1])), shape=(faces, faces))
    count, labels = connected_components(graph, directed=False)
    return bool((np.bincount(labels, weights=volume, minlength=count) > 0).all())

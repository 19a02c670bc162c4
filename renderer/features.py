"""Per-mesh geometry the line passes read: unique edges, faces per edge, dihedrals, normals.

Computed once per mesh (the caller caches it by ``Mesh.content_hash``); per request only
thresholds such as :func:`crease_edges` run.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import ClassVar, TypeVar

import numpy as np
from numpy.typing import NDArray

from renderer.mesh import Mesh
from renderer.triangles import BLOCK, edge_cross, row_norms
from renderer.types import Edges, Faces, Mask, Normals

SMOOTH_ANGLE_DEG = 60.0  # shading normals split at creases sharper than this
MAX_SMOOTH_VALENCE = 1024  # corners at busier vertices (huge fans) are shaded flat
_PAIR_BLOCK = 1 << 22  # corner/face pairs per block while smoothing: bounds memory
# a vertex whose faces all lie within half the smooth angle (less 1 deg, far above rounding)
# of their summed normal smooths every corner alike: one sum per vertex, no pairs
_EASY_COS = float(np.cos(np.radians(SMOOTH_ANGLE_DEG / 2 - 1.0)))
_T = TypeVar("_T", bound=np.generic)


class MeshFeatures:
    """View-independent features of one mesh; every array is read-only, the object frozen.

    Attributes
    ----------
    edges : (m, 2) int32
        Unique undirected edges, each row ``v0 < v1``, rows in lexicographic order.
    edge_faces : (m, 2) int32
        The first two faces (lowest ids) on each edge, ``-1`` where there is none.
    edge_face_count : (m,) int32
        Faces on each edge: 1 boundary, 2 manifold, more than 2 non-manifold.
    face_normals : (f, 3) float32
        Unit normals from the winding as given (not made consistent).
    face_areas : (f,) float32
        Triangle areas, in squared mesh units.
    dihedral_deg : (m,) float32
        Angle between the two face normals, degrees (0 = flat); NaN unless manifold.
    vertex_normals : (n, 3) float32
        Area-weighted smooth normals, unit. Lazy: given as a function, made on first use
        (smooth contours, back-face and texture silhouettes, normal smoothing need them;
        toon, hidden lines and SVG do not).
    corner_normals : (f, 3, 3) float32
        Shading normal at each triangle corner: the area-weighted mean of the faces around
        that vertex whose normal is within ``SMOOTH_ANGLE_DEG`` of this face's, unit.
    face_sides : (f, 3) int32
        Per face, the rows of ``edges`` of its sides (v0, v1), (v1, v2), (v2, v0): the
        inverse of the edge sort (smooth and light contours, the SVG's face neighbours).
    """

    # the attributes, in the order above: what a serializer stores (vertex_normals made if lazy)
    FIELDS: ClassVar[tuple[str, ...]] = ("edges", "edge_faces", "edge_face_count", "face_normals", "face_areas",
                                         "dihedral_deg", "vertex_normals", "corner_normals", "face_sides")
    __slots__ = ("edges", "edge_faces", "edge_face_count", "face_normals", "face_areas", "dihedral_deg",
                 "corner_normals", "face_sides", "_vertex_normals")
    edges: Edges
    edge_faces: NDArray[np.int32]
    edge_face_count: NDArray[np.int32]
    face_normals: Normals
    face_areas: NDArray[np.float32]
    dihedral_deg: NDArray[np.float32]
    corner_normals: NDArray[np.float32]
    face_sides: NDArray[np.int32]
    _vertex_normals: Normals | Callable[[], Normals]

    def __init__(self, *, edges: Edges, edge_faces: NDArray[np.int32], edge_face_count: NDArray[np.int32],
                 face_normals: Normals, face_areas: NDArray[np.float32], dihedral_deg: NDArray[np.float32],
                 vertex_normals: Normals | Callable[[], Normals], corner_normals: NDArray[np.float32],
                 face_sides: NDArray[np.int32]) -> None:
        fields = {"edges": edges, "edge_faces": edge_faces, "edge_face_count": edge_face_count,
                  "face_normals": face_normals, "face_areas": face_areas, "dihedral_deg": dihedral_deg,
                  "corner_normals": corner_normals, "face_sides": face_sides, "_vertex_normals": vertex_normals}
        for name, value in fields.items():
            object.__setattr__(self, name, value)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"MeshFeatures is frozen: cannot set {name!r}")

    @property
    def vertex_normals(self) -> Normals:
        """(n, 3) float32 unit area-weighted smooth normals (made on first use)."""
        normals = self._vertex_normals
        if callable(normals):
            normals = normals()
            object.__setattr__(self, "_vertex_normals", normals)
        return normals

    @property
    def manifold(self) -> Mask:
        """(m,) bool: edges with exactly two faces."""
        mask: Mask = self.edge_face_count == 2
        return mask

    @property
    def boundary_edges(self) -> Edges:
        """(k, 2) int32: edges with one face, rows sorted."""
        edges: Edges = self.edges[self.edge_face_count == 1]
        return edges

    @property
    def non_manifold_edges(self) -> Edges:
        """(k, 2) int32: edges with more than two faces, rows sorted."""
        edges: Edges = self.edges[self.edge_face_count > 2]
        return edges


def crease_edges(features: MeshFeatures, angle_deg: float) -> Edges:
    """Manifold edges whose dihedral angle exceeds ``angle_deg`` (degrees).

    Returns
    -------
    (k, 2) int32, rows sorted, in the order of ``features.edges``.
    """
    edges: Edges = features.edges[features.manifold & (features.dihedral_deg > angle_deg)]
    return edges


def material_boundary_edges(features: MeshFeatures, face_material: NDArray[np.int32],
                            face_part: NDArray[np.int32]) -> Edges:
    """Manifold edges whose two faces carry different materials or belong to different parts.

    Returns
    -------
    (k, 2) int32, rows sorted, in the order of ``features.edges``.
    """
    if _constant(face_material) and _constant(face_part):  # one material, one part: none
        return features.edges[:0]
    ef = features.edge_faces
    f0, f1 = ef[:, 0], np.maximum(ef[:, 1], 0)  # a missing second face is masked out below
    differ = (face_material[f0] != face_material[f1]) | (face_part[f0] != face_part[f1])
    edges: Edges = features.edges[features.manifold & differ]
    return edges


def _constant(values: NDArray[np.int32]) -> bool:
    return len(values) == 0 or bool(values.min() == values.max())


def compute_features(mesh: Mesh) -> MeshFeatures:
    """Edges, faces per edge, dihedral angles and normals of ``mesh``. Vectorised, no loops."""
    faces, n_vertices = mesh.faces, len(mesh.vertices)
    cross = edge_cross(mesh.vertices, faces)  # |cross| = 2 * area
    twice_area = row_norms(cross)
    face_normals = np.empty_like(cross)
    for start in range(0, len(cross), BLOCK):  # blocks: small temporaries, reused
        area = twice_area[start:start + BLOCK]
        np.divide(cross[start:start + BLOCK], np.where(area > 0, area, 1.0)[:, None],
                  out=face_normals[start:start + BLOCK])
    edges, edge_faces, counts, sides = _edges(faces, n_vertices)

    # dihedral = acos(n0 . n1) on manifold edges; rounding can push |cos| past 1
    dihedral = np.full(len(edges), np.nan, dtype=np.float32)
    two = np.flatnonzero(counts == 2)
    for start in range(0, len(two), BLOCK):  # blocks: small temporaries, reused
        at = two[start:start + BLOCK]
        ef = np.take(edge_faces, at, axis=0)
        cos = np.einsum("ij,ij->i", np.take(face_normals, ef[:, 0], axis=0), np.take(face_normals, ef[:, 1], axis=0))
        dihedral[at] = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))

    starts, valence, incident = _vertex_corners(faces, n_vertices)
    corner = _corner_normals(faces, cross, twice_area, face_normals, starts, valence, incident)
    # where the faces cancel (a doubled sheet) a vertex takes its first face's normal
    first_face = incident[np.minimum(starts, len(incident) - 1)] // 3
    first_face[valence == 0] = -1  # unused vertices (none in a loaded Mesh): +z
    normals32 = _frozen(face_normals.astype(np.float32))
    return MeshFeatures(
        edges=_frozen(edges),
        edge_faces=_frozen(edge_faces),
        edge_face_count=_frozen(counts),
        face_normals=normals32,
        face_areas=_frozen((0.5 * twice_area).astype(np.float32)),
        dihedral_deg=_frozen(dihedral),
        vertex_normals=lambda: _vertex_normals(mesh, normals32, first_face),
        corner_normals=_frozen(corner.reshape(-1, 3, 3)),
        face_sides=_frozen(sides.reshape(-1, 3)),
    )


def _vertex_normals(mesh: Mesh, face_normals: Normals, first_face: NDArray[np.int64]) -> Normals:
    """(n, 3) float32 unit sums of the cross products of each vertex's faces; a vertex
    whose faces cancel takes the normal of its ``first_face`` (-1: none, +z).

    The float64 cross products are made again (the same bits as the load's), so the lazy
    normals are those an eager computation gave; a face normal in float32 is the float64
    one rounded, so the fallback rounds to the same bits.
    """
    cross = edge_cross(mesh.vertices, mesh.faces)
    fallback = np.where((first_face >= 0)[:, None], face_normals[np.maximum(first_face, 0)].astype(np.float64),
                        (0.0, 0.0, 1.0))
    normals = _unit(_sum_per_vertex(mesh.faces, cross, len(mesh.vertices)), fallback=fallback)
    return _frozen(normals.astype(np.float32))


def _edges(
    faces: Faces, n_vertices: int
) -> tuple[Edges, NDArray[np.int32], NDArray[np.int32], NDArray[np.int32]]:
    """Unique edges, their first two faces and face counts, and the edge of each half-edge
    (3f,) (half-edge ``3i + k`` is side k of face i), from one sort of half-edge keys.

    The sort need not be stable (an unstable one is several times faster): the two lowest
    faces of each edge are its two lowest half-edge ids (half-edge ``3i + k`` is on face
    ``i``), found with two ``minimum.reduceat`` passes.
    """
    a, b = faces.ravel(), faces[:, [1, 2, 0]].ravel()  # half-edges a->b; face i: 3i..3i+2
    # key = lo * n + hi: integer order of keys = lexicographic order of (v0, v1); built in
    # place (on a many-million-face mesh fresh memory costs more than the arithmetic)
    key = np.minimum(a, b).astype(np.int64)
    key *= n_vertices
    key += np.maximum(a, b)
    del b
    order = np.argsort(key)
    sorted_key = np.take(key, order)
    starts = np.empty(len(sorted_key), dtype=bool)
    starts[:1] = True
    np.not_equal(sorted_key[1:], sorted_key[:-1], out=starts[1:])
    first = np.flatnonzero(starts)
    # the edge of each half-edge: its sorted position's rank among the distinct keys (the
    # ranks in the first half of the keys' memory, done with: no fresh memory for them)
    rank = key.view(np.int32)[:len(key)]
    np.cumsum(starts, dtype=np.int32, out=rank)
    rank -= 1
    del starts
    sides = np.empty(len(rank), dtype=np.int32)
    sides[order] = rank
    del rank, key
    counts = np.empty(len(first), dtype=np.int32)
    np.subtract(first[1:], first[:-1], out=counts[:-1], casting="unsafe")
    counts[-1:] = len(sorted_key) - first[-1:]
    edge_faces = np.empty((len(first), 2), dtype=np.int32)
    lowest = np.minimum.reduceat(order, first)  # the lowest half-edge of each edge
    # the second lowest: the highest of two; one face: -1; more (rare): the lowest once the
    # lowest is masked, over the half-edges of those edges only
    second = np.maximum.reduceat(order, first)
    second //= 3
    second[counts != 2] = -1
    busy = np.flatnonzero(counts > 2)
    if len(busy):
        size = counts[busy]
        at = np.repeat(first[busy] - (np.cumsum(size) - size), size) + np.arange(int(size.sum()))
        members = order[at]
        rest = np.where(members == np.repeat(lowest[busy], size), np.iinfo(order.dtype).max, members)
        second[busy] = np.minimum.reduceat(rest, np.cumsum(size) - size) // 3
    del order
    lowest //= 3
    edge_faces[:, 0] = lowest
    edge_faces[:, 1] = second
    del lowest, second
    unique = np.take(sorted_key, first)
    del sorted_key, first
    edges = np.empty((len(unique), 2), dtype=np.int32)
    edges[:, 1] = unique % n_vertices
    unique //= n_vertices
    edges[:, 0] = unique
    return edges, edge_faces, counts, sides


def _vertex_corners(
    faces: Faces, n_vertices: int
) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """CSR vertex -> corners: the corners on v are ``incident[starts[v]:starts[v] +
    valence[v]]`` (corner ``3i + k`` is on face ``i``), in corner order."""
    flat = faces.ravel()
    # sorting unique keys (vertex, corner position) = a stable sort by vertex, but ~4x faster
    key = flat.astype(np.int64)
    key *= len(flat)
    key += np.arange(len(flat))
    incident = np.argsort(key)
    del key
    valence = np.bincount(flat, minlength=n_vertices)
    starts = np.cumsum(valence) - valence
    return starts, valence, incident


def _sum_per_vertex(
    faces: Faces, cross: NDArray[np.float64], n_vertices: int
) -> NDArray[np.float64]:
    """(n, 3): sum of the area-weighted normals (cross products) of the faces on each vertex."""
    flat = faces.ravel()
    # corner order, as np.repeat(cross, 3, axis=0) gives it, one contiguous column at a time
    columns = [np.bincount(flat, np.repeat(cross[:, k], 3), minlength=n_vertices) for k in range(3)]
    return np.stack(columns, axis=1)


def _corner_normals(
    faces: Faces,
    cross: NDArray[np.float64],
    twice_area: NDArray[np.float64],
    face_normals: NDArray[np.float64],
    starts: NDArray[np.int64],
    valence: NDArray[np.int64],
    incident: NDArray[np.int64],
) -> NDArray[np.float32]:
    """(3f, 3) float32 unit: per corner, the sum of ``cross`` over the faces around its vertex
    whose normal is within SMOOTH_ANGLE_DEG of the corner's face normal (its own included).

    Fast path: at a vertex whose faces all lie within ``SMOOTH_ANGLE_DEG / 2`` (less a
    margin far above rounding) of the sum of their ``cross``, any two faces are within
    SMOOTH_ANGLE_DEG, so every corner there takes all of them: one sum per vertex, added in
    the order the pair path adds (the same bits). Elsewhere every (corner, incident face)
    pair is expanded with ``np.repeat``, masked by the angle test and summed per corner with
    ``np.add.reduceat``; blocks of corners bound the memory. Columns are kept apart ((3, f)
    float32): 1-D gathers are several times faster.
    """
    n_faces = len(faces)
    cos_limit = np.float32(np.cos(np.radians(SMOOTH_ANGLE_DEG)))
    normals_t = np.ascontiguousarray(face_normals.T, dtype=np.float32)  # (3, f)
    cross_t = np.zeros((3, n_faces + 1), dtype=np.float32)  # last column 0: masked pairs
    cross_t[:, :-1] = cross.T
    corner_vertex = faces.ravel()
    incident_face = incident // 3
    area32 = twice_area.astype(np.float32)
    smooth_unit = np.empty((len(valence), 3), dtype=np.float32)
    least = np.full(len(valence), -1.0, dtype=np.float32)
    for v0, v1 in _vertex_blocks(starts, valence):  # blocks of vertices: small temporaries
        c0, c1 = int(starts[v0]), int(starts[v1 - 1] + valence[v1 - 1])
        block_face = incident_face[c0:c1]
        block_valence = valence[v0:v1]
        used = np.flatnonzero(block_valence > 0)
        local = starts[v0:v1][used] - c0
        # the sum over all faces at each vertex, added in the order the pair path adds them
        # (the same bits): what every corner of an easy vertex takes
        pair_cross = [np.take(row, block_face) for row in cross_t]
        per_vertex = np.zeros((v1 - v0, 3))
        if len(used):
            for k, column in enumerate(pair_cross):
                per_vertex[used, k] = np.add.reduceat(column, local)
        unit = _unit(per_vertex, fallback=np.array([0.0, 0.0, 1.0])).astype(np.float32)
        smooth_unit[v0:v1] = unit
        # the least cos(face normal, that sum) over each vertex's faces, in CSR order
        cos_vertex = np.zeros(c1 - c0, dtype=np.float32)
        for k, column in enumerate(pair_cross):
            cos_vertex += column * np.repeat(unit[:, k], block_valence)
        cos_vertex /= np.maximum(np.take(area32, block_face), np.float32(1e-30))
        if len(used):
            least[v0 + used] = np.minimum.reduceat(cos_vertex, local)
    easy = (least >= _EASY_COS) & (valence <= MAX_SMOOTH_VALENCE)
    out = np.take(smooth_unit, corner_vertex, axis=0)  # other corners: overwritten below
    flat = np.take(valence > MAX_SMOOTH_VALENCE, corner_vertex)  # huge fans: shaded flat
    if flat.any():
        out[flat] = normals_t.T[np.flatnonzero(flat) // 3]
    smooth = np.flatnonzero(~(flat | np.take(easy, corner_vertex)))
    if not len(smooth):  # a smooth scan: every vertex was easy
        return out
    corner_face = np.repeat(np.arange(n_faces), 3)
    ends = np.cumsum(valence[corner_vertex[smooth]])
    cuts = np.searchsorted(ends, np.arange(_PAIR_BLOCK, ends[-1] if len(ends) else 0, _PAIR_BLOCK))
    for corners in np.split(smooth, cuts):  # a few blocks of corners, never one per face
        if not len(corners):
            continue
        deg = valence[corner_vertex[corners]]
        offset = np.cumsum(deg) - deg  # where each corner's pairs start
        rank = np.arange(int(deg.sum())) - np.repeat(offset, deg)
        pair_face = incident_face[np.repeat(starts[corner_vertex[corners]], deg) + rank]
        own_face = np.repeat(corner_face[corners], deg)
        # cos = n_own . n_pair, one 1-D gather per component (much faster than 2-D gathers)
        cos = np.zeros(len(pair_face), dtype=np.float32)
        for row in normals_t:  # x, y, z
            cos += np.take(row, own_face) * np.take(row, pair_face)
        chosen = np.where(cos >= cos_limit, pair_face, n_faces)  # masked pairs add zero
        summed = np.stack([np.add.reduceat(np.take(row, chosen), offset) for row in cross_t], 1)
        out[corners] = _unit(summed.astype(np.float64), fallback=face_normals[corner_face[corners]])
    return out


def _vertex_blocks(starts: NDArray[np.int64], valence: NDArray[np.int64]) -> list[tuple[int, int]]:
    """Ranges ``[v0, v1)`` of vertices covering all of them, each with about ``3 * BLOCK``
    corners (at least one vertex)."""
    n = len(valence)
    if n == 0:
        return []
    ends = starts + valence
    cuts = np.searchsorted(ends, np.arange(3 * BLOCK, int(ends[-1]), 3 * BLOCK), side="right")
    bounds = np.unique(np.r_[0, cuts, n])
    return [(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


def _unit(v: NDArray[np.float64], *, fallback: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rows of ``v`` scaled to unit length; zero rows take ``fallback`` (broadcast)."""
    norm = np.sqrt(np.einsum("ij,ij->i", v, v))[:, None]
    if norm.all():  # the common case, without the masks
        unit: NDArray[np.float64] = v / norm
    else:
        unit = np.where(norm > 0, v / np.where(norm > 0, norm, 1.0), fallback)
    return unit


def _frozen(a: NDArray[_T]) -> NDArray[_T]:
    """``a`` made contiguous and read-only: features are shared between requests."""
    a = np.ascontiguousarray(a)
    a.flags.writeable = False
    return a

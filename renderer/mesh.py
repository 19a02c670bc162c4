"""Load a mesh file into plain arrays: parse with trimesh, validate, merge by position.

Positions merge for adjacency; appearance (UVs, vertex colors, material and part of each
face) stays per corner, read by :mod:`renderer.assets`. A ``.zip`` upload carries a model with
the files it references. Every problem with the input becomes a :class:`MeshError` (or
:class:`UnsupportedFormat`, :class:`LimitExceeded`) whose message says what is wrong; no
trimesh or numpy exception leaks.
"""

from __future__ import annotations

import hashlib
import io
from dataclasses import dataclass, field
from functools import cache
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

from renderer.assets import gltf, obj
from renderer.assets.archive import ArchiveLimits, open_archive
from renderer.assets.materials import Material
from renderer.assets.off import attach_coff_colors
from renderer.assets.scene import (
    DEFAULT_PART,
    Appearance,
    Baked,
    CornerColor,
    CornerUV,
    FaceIds,
    Look,
    bake,
    read_only,
)
from renderer.assets.threemf import attach_3mf_colors
from renderer.assets.trimesh_look import PlainLook
from renderer.assets.upload import Upload, open_upload
from renderer.errors import LimitExceeded, MeshError, UnsupportedFormat
from renderer.triangles import twice_areas
from renderer.types import Faces, Mask, Points

# normalised name -> (trimesh file_type, name for messages); 3MF needs trimesh's lxml extra
_FORMATS: dict[str, tuple[str, str]] = {
    "obj": ("obj", "OBJ"),
    "stl": ("stl", "STL"),
    "ply": ("ply", "PLY"),
    "off": ("off", "OFF"),
    "glb": ("glb", "GLB"),
    "gltf": ("gltf", "glTF"),
    "3mf": ("3mf", "3MF"),
    "zip": ("zip", "zip archive"),  # a model with the files it references
}
_TEXT_FORMATS = frozenset({"obj", "off", "gltf"})
_AREA_RTOL = 1e-12  # a face is degenerate when |cross| <= this * (largest bbox side)^2
_NOT_GIVEN: FaceIds = np.zeros(0, dtype=np.int32)  # Mesh field default: filled in __post_init__


@dataclass(frozen=True, eq=False)
class Mesh:
    """A validated triangle mesh, vertices merged by position, appearance kept per corner.

    Every array is read-only. Only the first four fields are required: built without the
    rest, a mesh has no UVs, colors or materials and one part.

    Attributes
    ----------
    vertices : (n, 3) float32
        Unique positions (UV and normal seams merged); every vertex is used by a face.
    faces : (f, 3) int32
        Triangles; no repeated vertex, no zero area.
    content_hash : str
        sha256 hex of the format name and the input bytes: the mesh id and cache key.
    source_format : str
        Normalised format of the model read, one of ``"obj" "stl" "ply" "off" "glb" "gltf"
        "3mf"`` (for a ``.zip`` upload, the format of the model inside it).
    corner_uv : (f, 3, 2) float32 or None
        Base color texture coordinates at each face's corners, in glTF's convention: u to
        the right, v down, (0, 0) the top-left corner of ``Texture.pixels`` (OBJ/PLY v is
        flipped to this). Corners of geometry without UVs hold (0, 0). None if no geometry
        has UVs.
    corner_color : (f, 3, 4) float32 or None
        Vertex colors (glTF ``COLOR_0``, PLY/OFF/OBJ colors, PLY face colors on all three
        corners) as RGBA in [0, 1]: the file's values scaled linearly (8-bit / 255, 16-bit /
        65535, floats as written), no color-space conversion. White on geometry without
        colors. None if no geometry has any.
    face_material : (f,) int32
        Index into ``materials``; -1 where the file gives the face no material.
    face_part : (f,) int32
        Index into ``parts``.
    materials : tuple of Material
        The materials at least one face uses, in the order their faces first appear.
    parts : tuple of str
        Named pieces: glTF nodes, OBJ objects/groups, 3MF objects; ``("mesh",)`` for formats
        without names. Every part has faces.
    warnings : tuple of str
        What was read differently than written (a texture not in the upload, an
        unsupported texture coordinate set), each saying what was done instead.
    """

    vertices: Points
    faces: Faces
    content_hash: str
    source_format: str
    corner_uv: CornerUV | None = None
    corner_color: CornerColor | None = None
    face_material: FaceIds = field(default_factory=lambda: _NOT_GIVEN)
    face_part: FaceIds = field(default_factory=lambda: _NOT_GIVEN)
    materials: tuple[Material, ...] = ()
    parts: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        f = len(self.faces)
        if self.face_material is _NOT_GIVEN:
            object.__setattr__(self, "face_material", read_only(np.full(f, -1, dtype=np.int32)))
        if self.face_part is _NOT_GIVEN:
            object.__setattr__(self, "face_part", read_only(np.zeros(f, dtype=np.int32)))
            object.__setattr__(self, "parts", self.parts or (DEFAULT_PART,))
        shapes = {
            "corner_uv": (self.corner_uv, (f, 3, 2)),
            "corner_color": (self.corner_color, (f, 3, 4)),
            "face_material": (self.face_material, (f,)),
            "face_part": (self.face_part, (f,)),
        }
        for name, (array, shape) in shapes.items():
            if array is not None and array.shape != shape:
                raise ValueError(f"Mesh.{name} has shape {array.shape}; {f} faces need {shape}")

    @property
    def bounds(self) -> NDArray[np.float64]:
        """(2, 3) float64: row 0 the minimum corner, row 1 the maximum corner."""
        v = self.vertices  # column by column: numpy's axis-0 reduction of (n, 3) is ~9x slower
        return np.array([[v[:, k].min() for k in range(3)], [v[:, k].max() for k in range(3)]], dtype=np.float64)

    def bounding_sphere(self) -> tuple[NDArray[np.float64], float]:
        """(3,) float64 center (the bbox center) and the radius reaching the farthest vertex."""
        center = self.bounds.mean(axis=0)
        radius = float(np.sqrt(((self.vertices - center) ** 2).sum(axis=1).max()))
        return center, radius


def content_hash(data: bytes, fmt: str, *, model: str | None = None) -> str:
    """sha256 hex of the normalised format name, a NUL and the file bytes.

    The one identity of a mesh: ``Mesh.content_hash``, the Renderer's cache key and the
    service's mesh id. A zip upload's ``model`` choice is part of it, as ``"zip:<model>"``
    in place of the format name.
    """
    hasher = content_hasher(fmt, model=model)
    hasher.update(data)
    return hasher.hexdigest()


def content_hasher(fmt: str, *, model: str | None = None) -> hashlib._Hash:
    """The sha256 of :func:`content_hash` before the file bytes: feed it the bytes in
    chunks (an upload streaming in), then ``hexdigest()``."""
    key = fmt if model is None else f"{fmt}:{model}"
    return hashlib.sha256(key.encode() + b"\0")


@cache
def supported_formats() -> tuple[str, ...]:
    """The normalised format names trimesh can read in this environment, sorted."""
    readable = trimesh.available_formats()
    return tuple(sorted(name for name, (ttype, _) in _FORMATS.items() if ttype in readable))


def detect_format(filename_or_format: str) -> str:
    """Normalised format name from a file name (``"bunny.OBJ"``) or a format (``"stl"``).

    Raises
    ------
    UnsupportedFormat
        The extension is unknown, or its reader is not installed here.
    """
    name = filename_or_format.strip().replace("\\", "/").rsplit("/", 1)[-1].lower()
    fmt = name.rsplit(".", 1)[-1]
    supported = ", ".join(supported_formats())
    if fmt == "3mf" and fmt not in supported_formats():
        raise UnsupportedFormat(
            "3MF files need the optional 'lxml' package, which is not installed on this "
            f"server; supported formats: {supported}"
        )
    if fmt not in supported_formats():
        raise UnsupportedFormat(
            f"unknown mesh format {fmt!r} (from {filename_or_format!r}); "
            f"supported formats: {supported}"
        )
    return fmt


def load_mesh(
    data: bytes,
    filename_or_format: str,
    *,
    max_faces: int = 2_000_000,
    max_bytes: int = 200 * 2**20,
    model: str | None = None,
    digest: str | None = None,
) -> Mesh:
    """Parse, validate and merge a mesh file given as bytes.

    A scene is flattened with its transforms; vertices are merged by exact float32
    position; faces with a repeated vertex or zero area are dropped with their appearance,
    as are unused vertices. A ``.zip`` is unpacked in memory (``max_bytes`` bounds it
    unpacked too); ``model`` names the model file in it when it holds several (ignored for
    other formats). Files a model references are read only from the archive, never from disk.
    ``digest``: ``content_hash(data, ...)`` when the caller has already computed it (a 5M-face
    scan's bytes take ~0.2 s to hash).

    Raises
    ------
    UnsupportedFormat, MeshError, LimitExceeded
        With a message a person can act on.
    """
    fmt = detect_format(filename_or_format)
    if len(data) > max_bytes:
        raise LimitExceeded(f"mesh file is {len(data):,} bytes; the limit is {max_bytes:,} bytes")
    if len(data) == 0:
        raise MeshError("mesh file is empty (0 bytes)")
    model = model if fmt == "zip" else None
    digest = digest or content_hash(data, fmt, model=model)
    limits = ArchiveLimits(max_bytes=max_bytes)
    upload = open_upload(data, fmt, model, limits)
    if upload.fmt == "3mf":
        open_archive(upload.data, limits, "3MF")
    scene, look = _parse(upload)
    baked = _flatten(scene, upload.fmt, max_faces, look)
    vertices, faces, keep = _merge_and_clean(baked.vertices, baked.faces)
    appearance: Appearance = baked.appearance.select(keep)
    return Mesh(
        vertices=read_only(vertices),
        faces=read_only(faces),
        content_hash=digest,
        source_format=upload.fmt,
        corner_uv=appearance.corner_uv,
        corner_color=appearance.corner_color,
        face_material=appearance.face_material,
        face_part=appearance.face_part,
        materials=appearance.materials,
        parts=appearance.parts,
        warnings=tuple(upload.resolver.warnings() + look.warnings + list(baked.warnings)),
    )


def _check_archive(data: bytes, max_bytes: int) -> None:
    """Refuse a 3MF container that is no zip or is over the archive limits."""
    open_archive(data, ArchiveLimits(max_bytes=max_bytes), "3MF")


def _parse(upload: Upload) -> tuple[trimesh.Scene, Look]:
    """Run trimesh's reader, then pick the format's look; any failure becomes a MeshError.

    glTF: its JSON is read first (buffers checked, materials tagged for the look); OBJ:
    split by object and group; OFF: COFF colors added to what trimesh read.
    """
    fmt, data, resolver = upload.fmt, upload.data, upload.resolver
    ttype, label = _FORMATS[fmt]
    if fmt in _TEXT_FORMATS:
        data = _as_utf8_text(data, label)
    look: Look = PlainLook(named_nodes=fmt == "3mf")
    if fmt in ("gltf", "glb"):
        doc = gltf.read_document(data, fmt)
        gltf.check_buffers(doc, resolver)
        look = gltf.GltfLook(doc, resolver)
        data = gltf.tag_materials(data, fmt, doc)
    options: dict[str, Any] = obj.READ_OPTIONS if fmt == "obj" else {}
    try:
        scene = trimesh.load_scene(
            io.BytesIO(data), file_type=ttype, process=False, resolver=resolver, **options
        )
    except MemoryError:
        raise
    except IndexError as exc:
        raise MeshError(
            f"could not parse the file as {label}: an index is out of range, most likely a "
            f"face refers to a vertex that does not exist ({exc})"
        ) from exc
    except Exception as exc:  # trimesh readers raise anything: ValueError, KeyError, TypeError
        reason = str(exc) or type(exc).__name__
        raise MeshError(f"could not parse the file as {label}: {reason}") from exc
    if fmt == "obj":  # after parsing: it counts the materials of the library trimesh fetched
        look = obj.ObjLook(resolver)
    if fmt == "off":
        attach_coff_colors(scene, data)
    if fmt == "3mf":
        look.warnings.extend(attach_3mf_colors(scene, data))
    return scene, look


def _as_utf8_text(data: bytes, label: str) -> bytes:
    """Text formats: refuse binary data; re-encode non-UTF-8 (Latin-1 assumed) as UTF-8."""
    if b"\0" in data:
        raise MeshError(f"could not parse the file as {label}: it holds binary data, not text")
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1").encode("utf-8")
    return data


def _flatten(scene: trimesh.Scene, fmt: str, max_faces: int, look: Look) -> Baked:
    """Validate each geometry, check the face limit, then bake the scene into one mesh."""
    meshes = [g for g in scene.geometry.values() if isinstance(g, trimesh.Trimesh)]
    if not scene.geometry:
        raise MeshError(f"could not parse the file as {_FORMATS[fmt][1]}: no geometry found in it")
    # instances count: one geometry placed k times contributes k times its faces
    placed = [scene.geometry[scene.graph[node][1]] for node in scene.graph.nodes_geometry]
    total = sum(len(g.faces) for g in placed if isinstance(g, trimesh.Trimesh))
    if total == 0:
        raise MeshError("mesh has no faces (is it a point cloud?)")
    for m in meshes:
        n, f = len(m.vertices), m.faces
        bad = f[(f < 0) | (f >= n)]
        if bad.size:
            raise MeshError(f"face index {int(bad[0])} out of range for {_vertices(n)}")
    nonfinite = sum(int((~np.isfinite(m.vertices).all(axis=1)).sum()) for m in meshes)
    if nonfinite:
        raise MeshError(f"mesh has {_vertices(nonfinite)} with NaN or infinite coordinates")
    if total > max_faces:
        raise LimitExceeded(f"mesh has {total:,} faces; the limit is {max_faces:,}")
    return bake(scene, look)


def _merge_and_clean(
    vertices: NDArray[np.float64], faces: NDArray[np.int64]
) -> tuple[Points, Faces, Mask]:
    """Merge equal float32 positions, drop degenerate faces and unused vertices.

    Returns the positions, the faces kept and (f,) bool: which input faces were kept.
    """
    with np.errstate(over="ignore"):
        v32 = vertices.astype(np.float32) + np.float32(0.0)  # + 0 turns -0.0 into 0.0
    overflow = int((~np.isfinite(v32).all(axis=1)).sum())
    if overflow:
        raise MeshError(
            f"mesh has {_vertices(overflow)} with NaN or infinite coordinates after applying "
            "the scene's transforms or converting to float32"
        )
    # exact merge: rows of float32 bit patterns are equal iff positions are equal
    unique, inverse = merge_rows(v32.view(np.int32))
    # int32 ids from here on (fewer than 2^31 vertices: the face limit is far below)
    v32, faces = np.take(v32, unique, axis=0), np.take(inverse.astype(np.int32), faces)
    # twice the area: |(b - a) x (c - a)|, compared to the mesh's scale
    twice_area = twice_areas(v32, faces)
    extent = float(np.ptp(v32, axis=0).max())
    keep = twice_area > _AREA_RTOL * extent**2
    if not keep.any():
        raise MeshError(f"all {len(faces):,} faces have zero area")
    if not keep.all():  # most meshes keep every face: no copy
        faces = faces[keep]
    used = np.zeros(len(v32), dtype=bool)
    used[faces.ravel()] = True
    if used.all():
        return v32, np.ascontiguousarray(faces), keep
    remap = (np.cumsum(used) - 1).astype(np.int32)
    return np.ascontiguousarray(v32[used]), np.take(remap, faces), keep


def merge_rows(rows: NDArray[np.int32]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Exact duplicates among the rows of (n, 3) int32 ``rows``, as
    ``trimesh.grouping.unique_rows(rows, keep_order=True)`` gives them: (k,) the index of
    each distinct row's first occurrence, ascending, and (n,) each row's position in it.

    One unstable (SIMD) sort of a 64-bit hash of each row instead of a sort of 12-byte
    records: equal rows hash alike, so they end up in one run of equal hashes. Should two
    different rows ever share a hash, the runs are no longer groups and the record sort
    decides.
    """
    if len(rows) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    u = rows.astype(np.int64) & 0xFFFFFFFF  # the bit patterns as unsigned 32-bit values
    h = ((u[:, 0] << 32) | u[:, 1]) ^ (u[:, 2] * np.int64(-7046029254386353131))  # wraps: fine
    order = np.argsort(h)
    sorted_h = np.take(h, order)
    same = np.flatnonzero(sorted_h[1:] == sorted_h[:-1])  # sorted row i + 1 hashes as row i
    # rows compared only where hashes are equal: there, different rows are a collision
    if len(same) and (np.take(rows, order[same], axis=0) != np.take(rows, order[same + 1], axis=0)).any():
        unique, inverse = trimesh.grouping.unique_rows(rows, keep_order=True)  # type: ignore[no-untyped-call]
        return np.asarray(unique, dtype=np.int64), np.asarray(inverse, dtype=np.int64)
    new_row = np.ones(len(rows), dtype=bool)
    new_row[same + 1] = False
    first = np.minimum.reduceat(order, np.flatnonzero(new_row))  # each group's first occurrence
    # groups in order of first occurrence (argsort of the distinct ``first``), by a scatter
    group_at = np.full(len(rows), -1, dtype=np.int64)
    group_at[first] = np.arange(len(first))
    kept = group_at >= 0
    position = np.empty(len(first), dtype=np.int64)
    position[group_at[kept]] = np.arange(len(first))
    inverse = np.empty(len(rows), dtype=np.int64)
    inverse[order] = position[np.cumsum(new_row) - 1]
    return np.flatnonzero(kept).astype(np.int64), inverse


def _vertices(count: int) -> str:
    """``"1 vertex"``, ``"12 vertices"``, ``"1,200 vertices"``: for messages."""
    return f"{count:,} vertex" if count == 1 else f"{count:,} vertices"

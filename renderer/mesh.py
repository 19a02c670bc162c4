"""Load a mesh file into plain arrays: parse with trimesh, validate, merge by position.

Every problem with the input becomes a :class:`MeshError` (or :class:`UnsupportedFormat`,
:class:`LimitExceeded`) whose message says what is wrong; no trimesh or numpy exception leaks.
"""

from __future__ import annotations

import hashlib
import io
import json
import zipfile
from dataclasses import dataclass
from functools import cache

import numpy as np
import trimesh
from numpy.typing import NDArray

from renderer.errors import LimitExceeded, MeshError, UnsupportedFormat
from renderer.types import Faces, Points

# normalised name -> (trimesh file_type, name for messages); 3MF needs trimesh's lxml extra
_FORMATS: dict[str, tuple[str, str]] = {
    "obj": ("obj", "OBJ"),
    "stl": ("stl", "STL"),
    "ply": ("ply", "PLY"),
    "off": ("off", "OFF"),
    "glb": ("glb", "GLB"),
    "gltf": ("gltf", "glTF"),
    "3mf": ("3mf", "3MF"),
}
_TEXT_FORMATS = frozenset({"obj", "off", "gltf"})
_AREA_RTOL = 1e-12  # a face is degenerate when |cross| <= this * (largest bbox side)^2


@dataclass(frozen=True, eq=False)
class Mesh:
    """A validated triangle mesh, vertices merged by position.

    Attributes
    ----------
    vertices : (n, 3) float32
        Unique positions (UV and normal seams merged); every vertex is used by a face.
    faces : (f, 3) int32
        Triangles; no repeated vertex, no zero area.
    content_hash : str
        sha256 hex of the format name and the input bytes: the mesh id and cache key.
    source_format : str
        Normalised format name, one of ``"obj" "stl" "ply" "off" "glb" "gltf" "3mf"``.
    """

    vertices: Points
    faces: Faces
    content_hash: str
    source_format: str

    @property
    def bounds(self) -> NDArray[np.float64]:
        """(2, 3) float64: row 0 the minimum corner, row 1 the maximum corner."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)]).astype(np.float64)

    def bounding_sphere(self) -> tuple[NDArray[np.float64], float]:
        """(3,) float64 center (the bbox center) and the radius reaching the farthest vertex."""
        center = self.bounds.mean(axis=0)
        radius = float(np.sqrt(((self.vertices - center) ** 2).sum(axis=1).max()))
        return center, radius


def content_hash(data: bytes, fmt: str) -> str:
    """sha256 hex of the normalised format name, a NUL and the file bytes.

    The one identity of a mesh: ``Mesh.content_hash``, the Renderer's cache key and the
    service's mesh id.
    """
    return hashlib.sha256(fmt.encode() + b"\0" + data).hexdigest()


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
) -> Mesh:
    """Parse, validate and merge a mesh file given as bytes.

    A scene is flattened with its transforms; vertices are merged by exact float32
    position; faces with a repeated vertex or zero area are dropped, as are unused vertices.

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
    digest = content_hash(data, fmt)
    if fmt == "3mf":
        _check_archive(data, max_bytes)
    baked_vertices, baked_faces = _flatten(_parse(data, fmt), fmt, max_faces)
    vertices, faces = _merge_and_clean(baked_vertices, baked_faces)
    vertices.flags.writeable = False
    faces.flags.writeable = False
    return Mesh(vertices=vertices, faces=faces, content_hash=digest, source_format=fmt)


def _check_archive(data: bytes, max_bytes: int) -> None:
    """Refuse a zip container (3MF) that is unreadable or expands beyond ``max_bytes``."""
    try:
        expanded = sum(info.file_size for info in zipfile.ZipFile(io.BytesIO(data)).infolist())
    except (zipfile.BadZipFile, ValueError) as exc:
        reason = f"not a valid zip archive ({exc})"
        raise MeshError(f"could not parse the file as 3MF: {reason}") from exc
    if expanded > max_bytes:
        raise LimitExceeded(
            f"archive expands to {expanded:,} bytes; the limit is {max_bytes:,} bytes"
        )


def _parse(data: bytes, fmt: str) -> trimesh.Scene:
    """Run trimesh's reader; any failure becomes a MeshError naming the format."""
    ttype, label = _FORMATS[fmt]
    if fmt in _TEXT_FORMATS:
        data = _as_utf8_text(data, label)
    if fmt == "gltf":
        _check_gltf_buffers(data)
    try:
        return trimesh.load_scene(io.BytesIO(data), file_type=ttype, process=False)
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


def _as_utf8_text(data: bytes, label: str) -> bytes:
    """Text formats: refuse binary data; re-encode non-UTF-8 (Latin-1 assumed) as UTF-8."""
    if b"\0" in data:
        raise MeshError(f"could not parse the file as {label}: it holds binary data, not text")
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1").encode("utf-8")
    return data


def _check_gltf_buffers(data: bytes) -> None:
    """A .gltf upload is self-contained: every buffer must be an embedded ``data:`` URI."""
    try:
        doc = json.loads(data)
    except ValueError as exc:
        raise MeshError(f"could not parse the file as glTF: not valid JSON ({exc})") from exc
    buffers = doc.get("buffers", []) if isinstance(doc, dict) else []
    external = [b.get("uri") for b in buffers if isinstance(b, dict)]
    external = [uri for uri in external if isinstance(uri, str) and not uri.startswith("data:")]
    if external:
        raise MeshError(
            f"glTF file refers to an external buffer {external[0]!r}; upload a .glb, or a "
            ".gltf whose buffers are embedded as data: URIs"
        )


def _flatten(
    scene: trimesh.Scene, fmt: str, max_faces: int
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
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
    baked = scene.to_mesh()
    return np.asarray(baked.vertices, dtype=np.float64), np.asarray(baked.faces, dtype=np.int64)


def _merge_and_clean(
    vertices: NDArray[np.float64], faces: NDArray[np.int64]
) -> tuple[Points, Faces]:
    """Merge equal float32 positions, drop degenerate faces and unused vertices."""
    with np.errstate(over="ignore"):
        v32 = vertices.astype(np.float32) + np.float32(0.0)  # + 0 turns -0.0 into 0.0
    overflow = int((~np.isfinite(v32).all(axis=1)).sum())
    if overflow:
        raise MeshError(
            f"mesh has {_vertices(overflow)} with NaN or infinite coordinates after applying "
            "the scene's transforms or converting to float32"
        )
    # exact merge: rows of float32 bit patterns are equal iff positions are equal
    unique, inverse = trimesh.grouping.unique_rows(  # type: ignore[no-untyped-call]
        v32.view(np.int32), keep_order=True
    )
    v32, faces = v32[unique], np.asarray(inverse, dtype=np.int64)[faces]
    # twice the area: |(b - a) x (c - a)|, compared to the mesh's scale
    tri = v32[faces].astype(np.float64)
    twice_area = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    extent = float(np.ptp(v32, axis=0).max())
    keep = twice_area > _AREA_RTOL * extent**2
    if not keep.any():
        raise MeshError(f"all {len(faces):,} faces have zero area")
    faces = faces[keep]
    used = np.zeros(len(v32), dtype=bool)
    used[faces.ravel()] = True
    remap = np.cumsum(used) - 1
    return np.ascontiguousarray(v32[used]), remap[faces].astype(np.int32)


def _vertices(count: int) -> str:
    """``"1 vertex"``, ``"12 vertices"``, ``"1,200 vertices"``: for messages."""
    return f"{count:,} vertex" if count == 1 else f"{count:,} vertices"

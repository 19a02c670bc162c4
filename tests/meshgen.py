"""Analytic test meshes as file bytes, for oracles that do not depend on the code under test.

Import as ``from meshgen import cube_obj`` (``tests/`` is on ``sys.path`` through its
``conftest.py``). Builders write the files by hand where that is short (OBJ, binary STL), so
a loader bug cannot hide in a matching exporter bug; other formats go through trimesh.
"""

from __future__ import annotations

import io
import zipfile
from collections.abc import Sequence

import numpy as np
import trimesh
from numpy.typing import NDArray

# unit cube corners, index = 4x + 2y + z over {-1, 1}
CUBE_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
# six quads, counter-clockwise seen from outside: -x +x -y +y -z +z
CUBE_QUADS = np.array(
    [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
)
CUBE_QUAD_NORMALS = np.array([[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]])


def obj_bytes(
    vertices: NDArray[np.float64],
    polygons: Sequence[Sequence[int]] | NDArray[np.int64],
    *,
    normals: bool = False,
) -> bytes:
    """OBJ text of ``vertices`` (n, 3) and ``polygons`` (0-based vertex ids, any length).

    With ``normals`` each polygon gets its own flat ``vn``: trimesh then splits every vertex
    along these normal seams, which loading must merge again.
    """
    lines = [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in vertices]
    for i, poly in enumerate(polygons):
        if normals:
            p0, p1, p2 = vertices[poly[0]], vertices[poly[1]], vertices[poly[2]]
            a, b, c = np.cross(p1 - p0, p2 - p0)
            lines.append(f"vn {a:.9g} {b:.9g} {c:.9g}")
            lines.append("f " + " ".join(f"{v + 1}//{i + 1}" for v in poly))
        else:
            lines.append("f " + " ".join(str(v + 1) for v in poly))
    return ("\n".join(lines) + "\n").encode()


def cube_obj(size: float = 2.0, *, normals: bool = True) -> bytes:
    """An axis-aligned cube of edge ``size`` centred on the origin: 6 quads (12 triangles)."""
    return obj_bytes(CUBE_CORNERS * size / 2, CUBE_QUADS, normals=normals)


def open_box_obj(size: float = 2.0) -> bytes:
    """The cube without its top (+z) quad: 10 triangles, 4 boundary edges at z = size / 2."""
    return obj_bytes(CUBE_CORNERS * size / 2, CUBE_QUADS[:5])


def cube_triangles(size: float = 2.0) -> NDArray[np.float64]:
    """(12, 3, 3) float64: the cube's triangles as corner positions, outward winding."""
    tris = CUBE_QUADS[:, [0, 1, 2, 0, 2, 3]].reshape(-1, 3)
    corners: NDArray[np.float64] = (CUBE_CORNERS * size / 2)[tris]
    return corners


def stl_binary_bytes(triangles: NDArray[np.float64]) -> bytes:
    """Binary STL of (f, 3, 3) triangles: 80-byte header, uint32 count, 50-byte records."""
    record = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
    rows = np.zeros(len(triangles), dtype=record)
    rows["corners"] = triangles
    return b"inkmesh test".ljust(80, b" ") + np.uint32(len(triangles)).tobytes() + rows.tobytes()


def uv_sphere_obj(n_lat: int = 24, n_lon: int = 48, radius: float = 1.0) -> bytes:
    """A latitude/longitude sphere, outward winding: quads between the ``n_lat - 1`` rings,
    triangle fans at the poles; ``2 * n_lon * (n_lat - 1)`` triangles in all."""
    theta = np.linspace(0, np.pi, n_lat + 1)[1:-1]  # ring polar angles, poles excluded
    phi = np.linspace(0, 2 * np.pi, n_lon, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    rings = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
    vertices = np.vstack([[0, 0, 1], rings.reshape(-1, 3), [0, 0, -1]]) * radius
    south, last = len(vertices) - 1, n_lat - 2

    def ring(i: int, j: int) -> int:
        return 1 + i * n_lon + j % n_lon

    polygons = [[0, ring(0, j), ring(0, j + 1)] for j in range(n_lon)]
    polygons += [
        [ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)]
        for i in range(last)
        for j in range(n_lon)
    ]
    polygons += [[south, ring(last, j + 1), ring(last, j)] for j in range(n_lon)]
    return obj_bytes(vertices, polygons)


def torus_point(u: NDArray[np.float64], v: NDArray[np.float64], major: float, minor: float) -> NDArray[np.float64]:
    """(..., 3) points of the torus around z: ``u`` around the axis, ``v`` around the tube."""
    ring = major + minor * np.cos(v)
    return np.stack([ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)], axis=-1)


def torus_obj(n_u: int = 128, n_v: int = 64, major: float = 1.0, minor: float = 0.4) -> bytes:
    """A torus around z, ``n_u`` × ``n_v`` quads, outward winding."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, n_u, endpoint=False),
                       np.linspace(0, 2 * np.pi, n_v, endpoint=False), indexing="ij")
    vertices = torus_point(u, v, major, minor).reshape(-1, 3)

    def at(i: int, j: int) -> int:
        return (i % n_u) * n_v + j % n_v

    polygons = [[at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)] for i in range(n_u) for j in range(n_v)]
    return obj_bytes(vertices, polygons)


# Three parallel plates in front of a target, seen face-on from +z: the target's bottom edge
# (y = 0, z = 0, x in [-3, 3]) lies behind 0, 1, 2, 3 plates over x in
# [-3, -2], [-2, 0], [0, 2], [2, 3] (plates at z = 1, 2, 3 reach from x = -2, 0, 2 to 3.5).
PLATE_STARTS = (-2.0, 0.0, 2.0)


def plates_obj() -> bytes:
    """The target quad x in [-3, 3], y in [0, 1] at z = 0 and the three plates (single-sided
    quads, y in [-2, 2]), all facing +z."""
    quads = [[(-3.0, 0.0, 0.0), (3.0, 0.0, 0.0), (3.0, 1.0, 0.0), (-3.0, 1.0, 0.0)]]
    quads += [[(x, -2.0, z), (3.5, -2.0, z), (3.5, 2.0, z), (x, 2.0, z)]
              for z, x in zip((1.0, 2.0, 3.0), PLATE_STARTS, strict=True)]
    vertices = np.array([p for q in quads for p in q])
    return obj_bytes(vertices, [[4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3] for i in range(len(quads))])


def export_bytes(geometry: trimesh.Trimesh | trimesh.Scene, file_type: str) -> bytes:
    """Export with trimesh to one self-contained file (glTF buffers embedded)."""
    if file_type == "gltf":
        scene = geometry if isinstance(geometry, trimesh.Scene) else trimesh.Scene(geometry)
        export = trimesh.exchange.gltf.export_gltf
        files = export(scene, embed_buffers=True)  # type: ignore[no-untyped-call]
        return bytes(files["model.gltf"])
    out = geometry.export(file_type=file_type)
    return out.encode() if isinstance(out, str) else bytes(out)


def two_cubes_glb(offset: float = 5.0) -> bytes:
    """A GLB scene holding two 2-unit cubes placed at x = -offset and x = +offset."""
    scene = trimesh.Scene()
    for dx in (-offset, offset):
        box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
        move = np.eye(4)
        move[0, 3] = dx
        scene.add_geometry(box, transform=move)
    return export_bytes(scene, "glb")


def zip_bytes(members: dict[str, bytes]) -> bytes:
    """A deflated zip archive of ``members`` (name -> content), e.g. an oversized 3MF."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, content in members.items():
            archive.writestr(name, content)
    return buffer.getvalue()

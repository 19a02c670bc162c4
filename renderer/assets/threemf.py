"""3MF: base materials and color groups, which trimesh's 3MF reader skips.

A 3MF model part lists its resources (``<basematerials>`` of named ``<base>``s with a
``displaycolor``, ``<m:colorgroup>`` of ``color``s) and objects whose triangles point into
them: ``pid`` names the resource, ``p1``/``p2``/``p3`` the entry at each corner (``p2`` and
``p3`` default to ``p1``; a base material takes the whole triangle, by ``p1``), and an
object's ``pid`` / ``pindex`` apply to triangles that name none. Colors are sRGB
``#RRGGBB[AA]``, used as stored.

Base materials become materials (named, with their color as base color: the mesh info lists
them, material boundaries see them); color groups become per-corner colors. trimesh reads
every object's vertices and triangles in file order; the object each geometry was made of is
found by comparing those arrays, so a geometry gets exactly its own object's look or none.
Texture groups are not read (a warning says so).
"""

from __future__ import annotations

import io
import zipfile
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import trimesh
from numpy.typing import NDArray

from renderer.assets.materials import Material

FACE_MATERIALS = "inkmesh_face_materials"  # geometry.metadata key: (per-face index, materials)

if TYPE_CHECKING:
    from lxml import etree  # type: ignore[import-untyped]


@dataclass(frozen=True)
class _Object:
    name: str
    vertices: NDArray[np.float64]  # (n, 3)
    faces: NDArray[np.int64]  # (f, 3)
    colors: NDArray[np.float32] | None  # (f, 3, 4) RGBA per corner from color groups, or None
    face_material: NDArray[np.int64]  # (f,) index into materials, -1: none
    materials: tuple[Material, ...]  # the part's base materials


def _rgba(text: str) -> tuple[float, float, float, float] | None:
    """``#RRGGBB`` or ``#RRGGBBAA`` as floats in [0, 1]; None when malformed."""
    hex_digits = text.strip().lstrip("#")
    if len(hex_digits) not in (6, 8):
        return None
    try:
        values = [int(hex_digits[i : i + 2], 16) / 255 for i in range(0, len(hex_digits), 2)]
    except ValueError:
        return None
    return (values[0], values[1], values[2], values[3] if len(values) == 4 else 1.0)


def _palette(entries: list[tuple[float, float, float, float] | None]) -> NDArray[np.float32]:
    """(k + 1, 4): the entries, a malformed one white, and a last row of white for
    indices out of range."""
    rows = [e if e is not None else (1.0, 1.0, 1.0, 1.0) for e in entries] + [(1.0, 1.0, 1.0, 1.0)]
    return np.array(rows, np.float32)


def _read_part(root: etree._Element, warnings: list[str]) -> list[_Object]:
    """The objects with a mesh of one model part, with the part's materials and colors."""
    materials: list[Material] = []
    bases: dict[str, tuple[int, int]] = {}  # basematerials id -> (first material, count)
    for group in root.iter("{*}basematerials"):
        entries = list(group.iter("{*}base"))
        bases[group.get("id", "")] = (len(materials), len(entries))
        for base in entries:
            rgba = _rgba(base.get("displaycolor", "")) or (1.0, 1.0, 1.0, 1.0)
            materials.append(Material(name=base.get("name") or f"material {len(materials)}", base_color=rgba))
    palettes = {g.get("id", ""): _palette([_rgba(c.get("color", "")) for c in g.iter("{*}color")])
                for g in root.iter("{*}colorgroup")}
    textured = {g.get("id", "") for g in root.iter("{*}texture2dgroup")}
    objects: list[_Object] = []
    for obj in root.iter("{*}object"):
        mesh = obj.find("{*}mesh")
        if mesh is None:
            continue
        vertices = np.array([[float(v.get("x", 0)), float(v.get("y", 0)), float(v.get("z", 0))]
                             for v in mesh.iter("{*}vertex")], np.float64).reshape(-1, 3)
        triangles = list(mesh.iter("{*}triangle"))
        faces = np.array([[int(t.get("v1", 0)), int(t.get("v2", 0)), int(t.get("v3", 0))] for t in triangles],
                         np.int64).reshape(-1, 3)
        name = obj.get("name", obj.get("id", ""))
        # a triangle without a pid takes the object's pid and pindex; with one, p1 is its own
        pids = np.array([t.get("pid", obj.get("pid")) or "" for t in triangles], dtype=object)
        default = obj.get("pindex", "0")
        p = np.array([[t.get("p1", default if t.get("pid") is None else "0")] * 3 for t in triangles],
                     dtype=object).reshape(-1, 3)
        for k, key in ((1, "p2"), (2, "p3")):
            p[:, k] = [t.get(key, p1) for t, p1 in zip(triangles, p[:, 0], strict=True)]
        corners = _ints(p)
        face_material = np.full(len(triangles), -1, np.int64)
        for pid, (first, count) in bases.items():
            on = pids == pid
            index = corners[on, 0]
            face_material[on] = np.where((index >= 0) & (index < count), first + index, -1)
        colors = None
        for pid, palette in palettes.items():
            on = pids == pid
            if not on.any():
                continue
            colors = np.ones((len(triangles), 3, 4), np.float32) if colors is None else colors
            index = corners[on]
            colors[on] = palette[np.where((index >= 0) & (index < len(palette) - 1), index, len(palette) - 1)]
        if textured and any(pid in textured for pid in pids.tolist()):
            warnings.append(f"3MF object {name!r} is textured (texture2dgroup); its textures are not read")
        objects.append(_Object(name, vertices, faces, colors, face_material, tuple(materials)))
    return objects


def _ints(values: NDArray[np.object_]) -> NDArray[np.int64]:
    """Resource indices as written; one that is not an integer is -1 (no entry)."""
    flat = []
    for value in values.ravel().tolist():
        try:
            flat.append(int(value))
        except (TypeError, ValueError):
            flat.append(-1)
    return np.array(flat, np.int64).reshape(values.shape)


def read_3mf_objects(data: bytes) -> tuple[list[_Object], list[str]]:
    """Every object with a mesh in every model part of the 3MF ``data`` (already checked
    against the archive limits), with its colors."""
    from lxml import etree  # the 3MF reader's own dependency (only 3MF needs it)

    parser = etree.XMLParser(resolve_entities=False, no_network=True, huge_tree=True)
    warnings: list[str] = []
    objects: list[_Object] = []
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        for info in archive.infolist():
            if not info.filename.lower().endswith(".model"):
                continue
            try:
                root = etree.fromstring(archive.read(info), parser)
            except etree.XMLSyntaxError:
                continue  # trimesh has already read (or refused) what it could
            objects += _read_part(root, warnings)
    return objects, warnings


def attach_3mf_colors(scene: trimesh.Scene, data: bytes) -> list[str]:
    """Give each geometry of the 3MF scene the materials and colors of the object it was read
    from (materials per face under ``metadata[FACE_MATERIALS]``, which the baking reads); the
    warnings of what is not read."""
    objects, warnings = read_3mf_objects(data)
    looks = [o for o in objects if o.colors is not None or (o.face_material >= 0).any()]
    if not looks:
        return warnings
    for name, geometry in list(scene.geometry.items()):
        if not isinstance(geometry, trimesh.Trimesh):
            continue
        faces = np.asarray(geometry.faces)
        match = next((o for o in looks if o.faces.shape == faces.shape and np.array_equal(o.faces, faces)
                      and np.array_equal(o.vertices, np.asarray(geometry.vertices))), None)
        if match is None:
            continue
        colored = geometry if match.colors is None else _with_corner_colors(geometry, match.colors)
        if colored is geometry:
            colored = trimesh.Trimesh(geometry.vertices, geometry.faces, process=False)
        colored.metadata[FACE_MATERIALS] = (match.face_material, match.materials)
        scene.geometry[name] = colored
    return warnings


def _with_corner_colors(geometry: trimesh.Trimesh, colors: NDArray[np.float32]) -> trimesh.Trimesh:
    """``geometry`` colored per corner: per face when every triangle is one color (its
    vertices stay shared), else with a vertex per corner (merged again by position later)."""
    rgba = np.round(colors * 255).astype(np.uint8)
    if (rgba == rgba[:, :1]).all():
        out = trimesh.Trimesh(geometry.vertices, geometry.faces, process=False)
        out.visual = trimesh.visual.ColorVisuals(mesh=out, face_colors=rgba[:, 0])
        return out
    faces = np.asarray(geometry.faces)
    out = trimesh.Trimesh(np.asarray(geometry.vertices)[faces].reshape(-1, 3),
                          np.arange(faces.size).reshape(-1, 3), process=False)
    out.visual = trimesh.visual.ColorVisuals(mesh=out, vertex_colors=rgba.reshape(-1, 4))
    return out

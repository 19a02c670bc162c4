"""3MF: the colors of base materials and color groups, which trimesh's 3MF reader skips.

A 3MF model part lists its resources (``<basematerials>`` with ``displaycolor``s,
``<m:colorgroup>`` with ``color``s) and objects whose triangles point into them: ``pid``
names the resource, ``p1``/``p2``/``p3`` the entry at each corner (``p2`` and ``p3`` default to
``p1``; a base material colors the whole triangle by ``p1``), and an object's ``pid`` /
``pindex`` apply to triangles that name none. Colors are sRGB ``#RRGGBB[AA]``, used as stored.

trimesh reads every object's vertices and triangles in file order; the object it made each
geometry of is found by comparing those arrays, so a geometry gets exactly its own object's
colors or none. Colors become per-corner colors of the geometry (the mesh info says
``vertex_colors``); texture groups are not read (a warning says so).
"""

from __future__ import annotations

import io
import zipfile
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import trimesh
from numpy.typing import NDArray

if TYPE_CHECKING:
    from lxml import etree  # type: ignore[import-untyped]


@dataclass(frozen=True)
class _Object:
    name: str
    vertices: NDArray[np.float64]  # (n, 3)
    faces: NDArray[np.int64]  # (f, 3)
    colors: NDArray[np.float32] | None  # (f, 3, 4) RGBA per corner, or None: no colors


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
    """The objects with a mesh of one model part, colored from the part's resources."""
    palettes: dict[str, NDArray[np.float32]] = {}
    base_ids: set[str] = set()
    for group in root.iter("{*}basematerials"):
        palettes[group.get("id", "")] = _palette([_rgba(b.get("displaycolor", "")) for b in group.iter("{*}base")])
        base_ids.add(group.get("id", ""))
    for group in root.iter("{*}colorgroup"):
        palettes[group.get("id", "")] = _palette([_rgba(c.get("color", "")) for c in group.iter("{*}color")])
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
        pids = [t.get("pid", obj.get("pid")) for t in triangles]
        colors = _triangle_colors(obj, triangles, pids, palettes, base_ids) if palettes else None
        if textured and any(pid in textured for pid in pids):
            warnings.append(f"3MF object {name!r} is textured (texture2dgroup); its textures are not read")
        objects.append(_Object(name, vertices, faces, colors))
    return objects


def _triangle_colors(obj: etree._Element, triangles: list[etree._Element], pids: list[str | None],
                     palettes: dict[str, NDArray[np.float32]], base_ids: set[str]) -> NDArray[np.float32] | None:
    """(f, 3, 4) corner colors of an object's triangles (``pids``: each one's resource);
    white where a triangle has none."""
    default_index = obj.get("pindex", "0")
    if not any(pid in palettes for pid in pids):
        return None
    first = [t.get("p1", default_index if t.get("pid") is None else "0") for t in triangles]
    corners = np.array([[p1, t.get("p2", p1), t.get("p3", p1)] for t, p1 in zip(triangles, first, strict=True)])
    colors = np.ones((len(triangles), 3, 4), np.float32)
    pid_array = np.array([pid if pid is not None else "" for pid in pids])
    for pid, palette in palettes.items():
        on = pid_array == pid
        if not on.any():
            continue
        index = np.array(corners[on], dtype=np.int64)
        if pid in base_ids:  # a base material colors the whole triangle
            index = np.repeat(index[:, :1], 3, axis=1)
        index = np.where((index >= 0) & (index < len(palette) - 1), index, len(palette) - 1)
        colors[on] = palette[index]
    return colors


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
    """Give each geometry of the 3MF scene the colors of the object it was read from; the
    warnings of what is not read."""
    objects, warnings = read_3mf_objects(data)
    colored = [o for o in objects if o.colors is not None]
    if not colored:
        return warnings
    for name, geometry in list(scene.geometry.items()):
        if not isinstance(geometry, trimesh.Trimesh):
            continue
        faces = np.asarray(geometry.faces)
        match = next((o for o in colored if o.faces.shape == faces.shape and np.array_equal(o.faces, faces)
                      and np.array_equal(o.vertices, np.asarray(geometry.vertices))), None)
        if match is None or match.colors is None:
            continue
        scene.geometry[name] = _with_corner_colors(geometry, match.colors)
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

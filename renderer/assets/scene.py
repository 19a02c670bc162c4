"""Bake a trimesh scene into one triangle soup with its appearance kept per corner.

Every placed geometry (scene node) is copied, moved by its transform exactly as
``trimesh.Scene.to_mesh`` does (so positions and faces are bit-identical to it), and
appended. Alongside, each face records its corners' UVs and colors, its material and its part.
trimesh's own concatenation would merge the visuals into one texture atlas (decoding every
image); this keeps them apart and decodes nothing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, TypeVar

import numpy as np
import trimesh
from numpy.typing import NDArray

from renderer.assets.materials import Material
from renderer.assets.threemf import FACE_MATERIALS
from renderer.types import Mask

CornerUV = NDArray[np.float32]  # (f, 3, 2) texture coordinates per triangle corner
CornerColor = NDArray[np.float32]  # (f, 3, 4) RGBA per triangle corner, in [0, 1]
FaceIds = NDArray[np.int32]  # (f,) an index per face

DEFAULT_PART = "mesh"  # the part of faces the file does not name (all of STL, PLY, OFF)
_T = TypeVar("_T")
_G = TypeVar("_G", bound=np.generic)


class Look(Protocol):
    """A format's reading of trimesh's visuals: which Material, which part name."""

    @property
    def warnings(self) -> list[str]:
        """What the look read differently than written; complete once baking is done."""
        ...

    def material(self, visual_material: object) -> Material | None:
        """The Material for a trimesh material object (one object per material in the file)."""
        ...

    def part(self, scene: trimesh.Scene, node: str, geometry: trimesh.Trimesh) -> str:
        """The part name of the scene node ``node`` that places ``geometry``."""
        ...


@dataclass(frozen=True, eq=False)
class Appearance:
    """What each face looks like; arrays aligned with a face array, all read-only.

    ``corner_uv`` / ``corner_color`` are None when no geometry has any; geometries without
    them get UV (0, 0) / white. ``face_material`` is -1 where the file gives no material.
    """

    corner_uv: CornerUV | None
    corner_color: CornerColor | None
    face_material: FaceIds
    face_part: FaceIds
    materials: tuple[Material, ...]
    parts: tuple[str, ...]

    def select(self, keep: Mask) -> Appearance:
        """The faces where ``keep`` is True; materials and parts left without faces are dropped."""
        every = bool(keep.all())  # the common case: no copies of per-face arrays

        def kept(array: NDArray[_G]) -> NDArray[_G]:
            return read_only(array if every else array[keep])

        material_ids, materials = _compact(kept(self.face_material), self.materials)
        part_ids, parts = _compact(kept(self.face_part), self.parts)
        return Appearance(
            corner_uv=None if self.corner_uv is None else kept(self.corner_uv),
            corner_color=None if self.corner_color is None else kept(self.corner_color),
            face_material=material_ids,
            face_part=part_ids,
            materials=materials,
            parts=parts,
        )


@dataclass(frozen=True, eq=False)
class Baked:
    """A scene flattened: (n, 3) float64 positions, (f, 3) int64 faces, their appearance."""

    vertices: NDArray[np.float64]
    faces: NDArray[np.int64]
    appearance: Appearance
    warnings: tuple[str, ...]


def bake(scene: trimesh.Scene, look: Look) -> Baked:
    """Flatten every placed Trimesh of ``scene``, in ``scene.graph.nodes_geometry`` order."""
    vertices: list[NDArray[np.float64]] = []
    faces: list[NDArray[np.int64]] = []
    uvs: list[CornerUV | None] = []
    colors: list[CornerColor | None] = []
    material_ids: list[FaceIds] = []
    part_ids: list[FaceIds] = []
    material_index: dict[int, int] = {}  # id(trimesh material) -> index in `found`, -1 unread
    found: list[Material] = []
    parts: dict[str, int] = {}
    warnings: list[str] = []
    offset = 0
    for node in scene.graph.nodes_geometry:
        transform, name = scene.graph[node]
        geometry = scene.geometry[name]
        if not isinstance(geometry, trimesh.Trimesh):
            continue
        placed = geometry
        if not trimesh.util.allclose(transform, np.eye(4), 1e-8):  # what apply_transform skips
            placed = geometry.copy(include_visual=False)
            placed.apply_transform(transform)  # may reverse each face's corners (mirroring)
        corners = np.asarray(placed.faces, dtype=np.int64)
        vertices.append(np.asarray(placed.vertices, dtype=np.float64))
        faces.append(corners + offset if offset else corners)  # the first: no copy
        offset += len(placed.vertices)
        uv, color, note = _corner_looks(geometry, corners, str(name))
        warnings += note
        uvs.append(uv)
        colors.append(color)
        visual_material = getattr(geometry.visual, "material", None)  # alive in the scene
        if visual_material is not None and id(visual_material) not in material_index:
            read = look.material(visual_material)
            material_index[id(visual_material)] = -1 if read is None else len(found)
            found += [] if read is None else [read]
        material = -1 if visual_material is None else material_index[id(visual_material)]
        part = parts.setdefault(look.part(scene, node, geometry), len(parts))
        own = geometry.metadata.get(FACE_MATERIALS)  # materials per face (3MF base materials)
        if own is not None:
            local, materials = own
            for m in materials:
                if id(m) not in material_index:
                    material_index[id(m)] = len(found)
                    found.append(m)
            mapping = np.array([material_index[id(m)] for m in materials] + [material], dtype=np.int32)
            material_ids.append(mapping[np.where(local >= 0, local, len(materials))])
        else:
            material_ids.append(np.full(len(corners), material, dtype=np.int32))
        part_ids.append(np.full(len(corners), part, dtype=np.int32))
    appearance = Appearance(
        corner_uv=_stack(uvs, faces, (3, 2), 0.0),
        corner_color=_stack(colors, faces, (3, 4), 1.0),
        face_material=read_only(np.concatenate(material_ids)),
        face_part=read_only(np.concatenate(part_ids)),
        materials=tuple(found),
        parts=tuple(parts),
    )
    return Baked(_join(vertices), _join(faces), appearance, tuple(warnings))


def _corner_looks(
    geometry: trimesh.Trimesh, corners: NDArray[np.int64], name: str
) -> tuple[CornerUV | None, CornerColor | None, list[str]]:
    """Per-corner UVs (glTF convention, v down) and colors of one geometry, from its visual."""
    visual = geometry.visual
    n = len(geometry.vertices)
    uv: CornerUV | None = None
    color: CornerColor | None = None
    notes: list[str] = []
    if isinstance(visual, trimesh.visual.TextureVisuals):
        raw_uv = visual.uv
        if raw_uv is not None and len(raw_uv) == n:
            flipped = np.asarray(raw_uv, dtype=np.float32)[:, :2].copy()
            flipped[:, 1] = 1.0 - flipped[:, 1]  # trimesh gives v up (OBJ); glTF and images: v down
            uv = flipped[corners]
        elif raw_uv is not None:
            notes.append(f"geometry {name!r} has {len(raw_uv):,} UVs for {n:,} vertices; its UVs are ignored")
        vertex_color = visual.vertex_attributes.get("color")  # glTF COLOR_0 beside a material
        if vertex_color is not None and len(vertex_color) == n:
            color = _unit_rgba(np.asarray(vertex_color))[corners]
    elif isinstance(visual, trimesh.visual.ColorVisuals):
        if visual.kind == "vertex":
            color = _unit_rgba(np.asarray(visual.vertex_colors))[corners]
        elif visual.kind == "face":
            per_face = _unit_rgba(np.asarray(visual.face_colors))
            color = np.repeat(per_face[:, None, :], 3, axis=1)
    return uv, color, notes


def _unit_rgba(colors: NDArray[np.generic]) -> NDArray[np.float32]:
    """(n, 3|4) colors of any dtype as (n, 4) float32 in [0, 1]: unsigned ints over their
    maximum (uint8 / 255, uint16 / 65535, glTF's normalized accessors), floats clipped."""
    if colors.dtype.kind == "u":
        unit = colors.astype(np.float32) / np.float32(np.iinfo(colors.dtype.str).max)
    else:
        unit = np.clip(np.nan_to_num(colors.astype(np.float32)), 0.0, 1.0)
    if unit.shape[1] == 3:
        unit = np.concatenate([unit, np.ones((len(unit), 1), np.float32)], axis=1)
    rgba: NDArray[np.float32] = unit[:, :4]
    return rgba


def _join(blocks: list[NDArray[_G]]) -> NDArray[_G]:
    """``np.vstack(blocks)``, without the copy of a single block (a scan: hundreds of MB)."""
    return blocks[0] if len(blocks) == 1 else np.vstack(blocks)


def _stack(
    blocks: list[NDArray[np.float32] | None],
    faces: list[NDArray[np.int64]],
    shape: tuple[int, int],
    fill: float,
) -> NDArray[np.float32] | None:
    """Concatenate per-geometry corner arrays, ``fill`` for geometries without; None if none has."""
    if all(b is None for b in blocks):
        return None
    filled = [
        np.full((len(f), *shape), fill, np.float32) if b is None else b for b, f in zip(blocks, faces, strict=True)
    ]
    return read_only(np.concatenate(filled))


def _compact(ids: FaceIds, items: tuple[_T, ...]) -> tuple[FaceIds, tuple[_T, ...]]:
    """Drop the items no face uses; renumber ``ids`` (keeping -1) in the items' order."""
    used = np.zeros(len(items) + 1, dtype=bool)
    used[ids + 1] = True  # slot 0 stands for -1
    used[0] = True
    remap = np.cumsum(used) - 2  # -1 stays -1, kept items count from 0
    kept = tuple(item for item, u in zip(items, used[1:], strict=True) if u)
    return read_only(remap[ids + 1].astype(np.int32)), kept


def read_only(array: NDArray[_G]) -> NDArray[_G]:
    """``array`` itself, made read-only (as every array a Mesh holds)."""
    array.flags.writeable = False
    return array

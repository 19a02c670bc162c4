"""OBJ: ``usemtl`` materials from the ``.mtl`` (``Kd``, ``d``, ``map_Kd``), ``o``/``g`` as parts.

trimesh reads the OBJ split by object, group and material (``split_objects``,
``split_groups``) and names each piece ``<object>_<group>_<material>``, the material only when
the library defines more than one. The part is that name without its material.
"""

from __future__ import annotations

import trimesh
from trimesh.visual.material import SimpleMaterial

from renderer.assets.materials import Material
from renderer.assets.resolver import UploadResolver, kind_of
from renderer.assets.scene import DEFAULT_PART
from renderer.assets.trimesh_look import material_from_trimesh

READ_OPTIONS = {"split_objects": True, "split_groups": True}  # trimesh.load_scene keywords
_UNNAMED = "geometry"  # trimesh's name for faces outside any o/g when it has no file name


class ObjLook:
    """Materials of an OBJ's library and part names from its objects and groups."""

    def __init__(self, resolver: UploadResolver) -> None:
        self._resolver = resolver
        self._count = 0
        self._textures: set[str] = set()
        self._read = 0  # materials that came through from the library
        self._defined = _library_size(resolver)
        self._suffixed = self._defined > 1  # trimesh suffixes the material only then

    @property
    def warnings(self) -> list[str]:
        """What trimesh drops silently: a library none of whose materials came through, images
        that did not decode."""
        fetched = list(self._resolver.fetched)  # the library first, then its images
        unread = self._defined > 0 and self._read == 0
        notes = [
            f"no face got a material of the library {name!r} (trimesh could not read it, or no "
            "usemtl names one of its materials); the model is read without its materials"
            for name in fetched[:1]
            if kind_of(name) == "material library" and unread
        ]
        return notes + [
            f"texture {name!r} could not be decoded (not an image Pillow reads); its material keeps its flat color"
            for name in fetched
            if kind_of(name) == "texture" and name not in self._textures
        ]

    def material(self, visual_material: object) -> Material | None:
        self._count += 1
        material = material_from_trimesh(visual_material, self._count - 1)
        self._read += material is not None
        if material is not None and material.texture is not None:
            self._textures.add(material.texture.name)
        return material

    def part(self, scene: trimesh.Scene, node: str, geometry: trimesh.Trimesh) -> str:
        material = getattr(geometry.visual, "material", None)
        name = node
        if self._suffixed and isinstance(material, SimpleMaterial) and material.name:
            if name == material.name:  # faces outside any o/g
                return DEFAULT_PART
            name = name.removesuffix(f"_{material.name}")
        return DEFAULT_PART if name == _UNNAMED else name


def _library_size(resolver: UploadResolver) -> int:
    """Materials the OBJ's library defines, counted as trimesh's ``parse_mtl`` keys them (by
    the name after ``newmtl``); the library is the first file the OBJ reader fetched."""
    if not resolver.fetched:
        return 0
    text = next(iter(resolver.fetched.values())).decode("utf-8", "replace")
    tokens = (line.split() for line in text.splitlines())
    return len({" ".join(t[1:]) for t in tokens if len(t) > 1 and t[0].lower() == "newmtl"})

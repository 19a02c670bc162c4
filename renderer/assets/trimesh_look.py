"""Materials as trimesh hands them over (MTL ``SimpleMaterial``, ``PBRMaterial``), and the look
of formats whose only names are trimesh's node names (3MF objects) or none (STL, PLY, OFF).
"""

from __future__ import annotations

import math

import numpy as np
import PIL.Image
import trimesh
from trimesh.visual.material import PBRMaterial, SimpleMaterial

from renderer.assets.materials import RGBA, AlphaMode, Material
from renderer.assets.scene import DEFAULT_PART
from renderer.assets.textures import Texture


def material_from_trimesh(material: object, index: int) -> Material | None:
    """A Material from trimesh's: MTL ``Kd`` exactly as written (trimesh rounds its own copy to
    8 bits), ``d`` (or ``Tr``) as alpha, ``map_Kd`` as texture; a PBRMaterial's factor, texture
    and alpha. None for anything else, and for trimesh's placeholder: the nameless gray
    SimpleMaterial it gives UVs that come without a material. ``index`` names materials that
    have no name.
    """
    if isinstance(material, SimpleMaterial) and "_name" not in vars(material):  # as Material.name tests
        return None
    name = getattr(material, "name", None)
    name = name if isinstance(name, str) and name else f"material {index}"
    if isinstance(material, SimpleMaterial):
        extra = material.kwargs
        rgb = _kd(extra.get("kd"))
        alpha = _alpha(extra)
        image = material.image if isinstance(material.image, PIL.Image.Image) else None
        return Material(
            name=name,
            base_color=_clip((*rgb, alpha)),
            texture=None if image is None else Texture.from_image(image, _image_name(image)),
            alpha_mode=AlphaMode.BLEND if alpha < 1.0 else AlphaMode.OPAQUE,
        )
    if isinstance(material, PBRMaterial):
        factor = material.baseColorFactor
        rgba = (1.0, 1.0, 1.0, 1.0) if factor is None else tuple(np.asarray(factor, np.float64) / 255.0)
        image = material.baseColorTexture if isinstance(material.baseColorTexture, PIL.Image.Image) else None
        mode = material.alphaMode if material.alphaMode in AlphaMode.__members__ else "OPAQUE"
        cutoff = material.alphaCutoff
        return Material(
            name=name,
            base_color=_clip(rgba),
            texture=None if image is None else Texture.from_image(image, _image_name(image)),
            alpha_mode=AlphaMode(mode),
            alpha_cutoff=0.5 if cutoff is None else float(cutoff),
        )
    return None


class PlainLook:
    """trimesh's materials as they are; part names are the scene's node names, or one
    ``DEFAULT_PART`` for formats without names."""

    def __init__(self, *, named_nodes: bool) -> None:
        self.named_nodes = named_nodes
        self.warnings: list[str] = []
        self._count = 0

    def material(self, visual_material: object) -> Material | None:
        self._count += 1
        return material_from_trimesh(visual_material, self._count - 1)

    def part(self, scene: trimesh.Scene, node: str, geometry: trimesh.Trimesh) -> str:
        return node if self.named_nodes else DEFAULT_PART


def _kd(value: object) -> tuple[float, float, float]:
    """MTL ``Kd`` as trimesh's ``parse_mtl`` keeps it (three floats); white when absent or
    malformed (the texture then shows as it is)."""
    if isinstance(value, list) and len(value) >= 3 and all(isinstance(x, int | float) for x in value[:3]):
        return float(value[0]), float(value[1]), float(value[2])
    return 1.0, 1.0, 1.0


def _alpha(extra: dict[str, object]) -> float:
    """MTL dissolve: ``d`` (1 opaque), else ``1 - Tr``; 1.0 when absent or unreadable."""
    for key, flip in (("d", False), ("tr", True)):
        value = extra.get(key)
        try:
            number = float(value[0] if isinstance(value, list) else value)  # type: ignore[arg-type]
        except (TypeError, ValueError, IndexError):
            continue
        if math.isfinite(number):
            return 1.0 - number if flip else number
    return 1.0


def _clip(rgba: tuple[float, ...]) -> RGBA:
    r, g, b, a = (min(max(float(x), 0.0), 1.0) for x in rgba)
    return r, g, b, a


def _image_name(image: PIL.Image.Image) -> str:
    """The file name trimesh's MTL reader records for ``map_Kd``, else a generic name."""
    path = image.info.get("file_path")
    return path if isinstance(path, str) and path else "texture"

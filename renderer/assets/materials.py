"""Materials as plain data: a base color, an optional texture, alpha handling, unlit.

The model a material follows is glTF 2.0's metallic-roughness base color: the surface color
is ``base_color x texture texel x vertex color``. Other formats map onto it (MTL ``Kd`` and
``map_Kd``, ``d``); PLY/OFF colors are vertex colors, not materials.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from renderer.assets.textures import Texture

RGBA = tuple[float, float, float, float]  # each in [0, 1]


class AlphaMode(enum.Enum):
    """glTF ``alphaMode``. MASK discards texels below the cutoff; BLEND is drawn opaque."""

    OPAQUE = "OPAQUE"
    MASK = "MASK"
    BLEND = "BLEND"


@dataclass(frozen=True)
class Material:
    """One material of a model.

    Attributes
    ----------
    name : str
        As in the file; materials without one are named ``"material <index>"``.
    base_color : (r, g, b, a) floats in [0, 1]
        glTF ``baseColorFactor`` (linear, exactly as written), MTL ``Kd`` with ``d`` as alpha.
    texture : Texture or None
        Base color texture (sRGB as stored); None when the model has none or it could not
        be read (then ``Mesh.warnings`` says why).
    alpha_mode : AlphaMode
        glTF ``alphaMode``; MTL ``d < 1`` reads as BLEND.
    alpha_cutoff : float
        glTF ``alphaCutoff`` (0.5 unless said): under MASK a texel whose alpha (texture x
        factor x vertex color) is below it is not drawn.
    unlit : bool
        ``KHR_materials_unlit``: the color is drawn as is, without lighting.
    """

    name: str
    base_color: RGBA = (1.0, 1.0, 1.0, 1.0)
    texture: Texture | None = None
    alpha_mode: AlphaMode = AlphaMode.OPAQUE
    alpha_cutoff: float = 0.5
    unlit: bool = False

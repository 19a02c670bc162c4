"""What a mesh's appearance amounts to, as plain JSON-ready data for the mesh info."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from renderer.assets.materials import RGBA

if TYPE_CHECKING:
    from renderer.mesh import Mesh


def asset_summary(mesh: Mesh) -> dict[str, Any]:
    """The materials, parts, vertex colors, textures and warnings of ``mesh``.

    Returns
    -------
    dict
        ``materials``: ``{"count", "items": [{"name", "base_color" ("#rrggbb", the factor
        x 255 as written, alpha left out), "textured"}]}``; ``parts``: ``[{"name",
        "faces"}]``; ``vertex_colors``: bool; ``textures``: ``{"count", "sizes":
        [[width, height], ...]}`` (each distinct texture once); ``warnings``: list of str.
    """
    textures = list({id(m.texture): m.texture for m in mesh.materials if m.texture is not None}.values())
    faces = np.bincount(mesh.face_part, minlength=len(mesh.parts))
    return {
        "materials": {
            "count": len(mesh.materials),
            "items": [
                {"name": m.name, "base_color": color_hex(m.base_color), "textured": m.texture is not None}
                for m in mesh.materials
            ],
        },
        "parts": [{"name": name, "faces": int(count)} for name, count in zip(mesh.parts, faces, strict=True)],
        "vertex_colors": mesh.corner_color is not None,
        "textures": {"count": len(textures), "sizes": [[t.width, t.height] for t in textures]},
        "warnings": list(mesh.warnings),
    }


def color_hex(color: RGBA) -> str:
    """``"#rrggbb"`` of an RGBA in [0, 1], each channel rounded to 8 bits; alpha left out."""
    r, g, b = (round(min(max(c, 0.0), 1.0) * 255) for c in color[:3])
    return f"#{r:02x}{g:02x}{b:02x}"

"""OFF: the per-vertex colors of a ``COFF`` file, which trimesh's OFF reader skips.

A COFF vertex line is ``x y z r g b [a]``: integers in 0..255, or floats in 0..1 (Geomview's
convention; a color written with a '.' or an exponent is a float).
"""

from __future__ import annotations

import re

import numpy as np
import trimesh
from numpy.typing import NDArray

_COMMENT = re.compile(r"#[^\n]*")
_LINE_BREAKS = re.compile(r"\s*\n\s*")  # also swallows blank lines
_FLOAT_MARK = re.compile(r"[.eE]")


def coff_colors(text: bytes, vertex_count: int) -> NDArray[np.float32] | None:
    """(n, 4) float32 RGBA in [0, 1] of a COFF file's ``vertex_count`` vertices, or None
    when it is plain OFF or its color columns are not uniform."""
    lines = _LINE_BREAKS.split(_COMMENT.sub("", text.decode("utf-8", "replace")).strip())
    head = lines[0].split(None, 1) if lines else []
    if not head or head[0].upper() != "COFF":
        return None
    # the counts follow the keyword, on its line or the next
    start = 1 if len(head) > 1 else 2
    rows = lines[start : start + vertex_count]
    tokens = " ".join(rows).split()
    columns = len(rows[0].split()) if rows else 0
    if len(rows) != vertex_count or columns not in (6, 7) or len(tokens) != columns * vertex_count:
        return None
    color_tokens = np.array(tokens).reshape(vertex_count, columns)[:, 3:]
    try:
        values = color_tokens.astype(np.float64)
    except ValueError:
        return None
    if not _FLOAT_MARK.search(" ".join(color_tokens.ravel().tolist())):
        values = values / 255.0
    if columns == 6:
        values = np.concatenate([values, np.ones((vertex_count, 1))], axis=1)
    rgba: NDArray[np.float32] = np.clip(values, 0.0, 1.0).astype(np.float32)
    return rgba


def attach_coff_colors(scene: trimesh.Scene, text: bytes) -> None:
    """Give the OFF scene's one geometry its COFF vertex colors, if the file has any."""
    meshes = [g for g in scene.geometry.values() if isinstance(g, trimesh.Trimesh)]
    if len(meshes) != 1:
        return
    colors = coff_colors(text, len(meshes[0].vertices))
    if colors is not None:
        meshes[0].visual = trimesh.visual.ColorVisuals(mesh=meshes[0], vertex_colors=colors)

"""How many bytes a drawing's SVG will take, known before it is written.

:func:`estimate_svg_bytes` bounds the output of :func:`renderer.vector.svg.write_svg` from
the drawing's arrays (paths × points), without building a string: each point is written as
``L`` and two numbers of at most ``digits + 4`` characters (sign, integer digits, ``.``,
two decimals, a space), each path costs its tag, and a halo path its style too; a raster
fill is base64 (4/3 of the PNG). The workers refuse a drawing whose bound passes
``INKMESH_MAX_SVG_BYTES`` (:class:`~renderer.errors.LimitExceeded`, 413) before writing it,
so a wireframe of millions of edges cannot build a string of gigabytes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from renderer.vector.polylines import Polylines
from renderer.vector.svg import Drawing

PATH_TAG = len('<path d=""/>\n')
HALO_STYLE = len(' stroke="#rrggbb" stroke-opacity="0.000" stroke-width="0000.00"')
FILL_STYLE = len(' fill="#rrggbb" fill-opacity="0.000"')
LAYER = 300  # a <g> with its Inkscape label and stroke attributes
HEADER = 600  # XML declaration, <svg>, <title>, background <rect>


@dataclass(frozen=True)
class SvgSize:
    bytes: int  # an upper bound of the SVG's length
    paths: int
    points: int


def _lines(lines: Polylines, per_path: int) -> tuple[int, int, int]:
    """(bytes, paths, points) of one set of polylines."""
    if len(lines) == 0:
        return 0, 0, 0
    largest = float(np.abs(lines.points[:, :2]).max(initial=0.0))
    digits = len(str(int(largest))) if np.isfinite(largest) else 20
    per_point = 1 + 2 * (digits + 4)
    points = len(lines.points)
    return points * per_point + len(lines) * (per_path + 1), len(lines), points


def estimate_svg_bytes(drawing: Drawing) -> SvgSize:
    total, paths, points = HEADER + len(drawing.metadata) * 6 + len(drawing.title) * 6, 0, 0  # escaping: ≤ 6×
    parts: list[tuple[Polylines, int]] = []
    for layer in drawing.layers:
        total += LAYER
        parts.append((layer.lines, PATH_TAG))
        if layer.halo is not None:
            parts.append((layer.halo.lines, PATH_TAG + HALO_STYLE))
    for region in drawing.vector_fill or ():
        parts.append((region.rings, PATH_TAG + FILL_STYLE))
    for lines, per_path in parts:
        b, p, n = _lines(lines, per_path)
        total, paths, points = total + b, paths + p, points + n
    if drawing.raster_fill is not None:
        total += LAYER + 4 * (len(drawing.raster_fill) + 2) // 3
    return SvgSize(total, paths, points)

"""Where each view's tile sits on a sheet or sprite: a grid of cells, in output pixels.

A cell is (column, row); cells are ``width`` × ``height`` plus a label band of ``label``
pixels under each tile, ``gap`` pixels of background between neighbours (none around the
edge), so with ``gap = 0`` and no labels the tiles abut and the sheet is exactly
columns × width wide.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from api_schemas.output import ProjectionMethod

LABEL_HEIGHT = 20  # pixels of the band under a labelled tile
TITLE_HEIGHT = 28  # pixels of a drawing sheet's title block, under everything

# Drawing sheets: the cell of each view. Third-angle puts each view on the side it is seen
# from (top above the front, right to its right); first-angle on the opposite side.
PROJECTION_CELLS: dict[ProjectionMethod, dict[str, tuple[int, int]]] = {
    "third_angle": {"top": (0, 0), "iso": (1, 0), "front": (0, 1), "right": (1, 1)},
    "first_angle": {"right": (0, 0), "front": (1, 0), "iso": (0, 1), "top": (1, 1)},
}


@dataclass(frozen=True)
class Tile:
    name: str
    x: int  # left, pixels from the sheet's left
    y: int  # top, pixels from the sheet's top
    width: int
    height: int


@dataclass(frozen=True)
class SheetLayout:
    width: int
    height: int
    tiles: tuple[Tile, ...]  # in view order
    label: int  # label band height under each tile, 0 = none
    footer: int = 0  # title block height at the bottom, 0 = none


def grid_cells(n: int, columns: int) -> list[tuple[int, int]]:
    """Row-major cells of ``n`` views, ``columns`` per row."""
    return [(i % columns, i // columns) for i in range(n)]


def default_columns(n: int, sprite: bool) -> int:
    """A sprite is one strip; a sheet is about square (⌈√n⌉ columns)."""
    return n if sprite else math.ceil(math.sqrt(n))


def lay_out(names: list[str], cells: list[tuple[int, int]], width: int, height: int, *,
            gap: int, label: int, footer: int = 0) -> SheetLayout:
    """The tiles of views ``names`` at ``cells``, each ``width`` × ``height`` pixels, and a
    ``footer`` band (the title block) under them all."""
    columns = max(c for c, _ in cells) + 1
    rows = max(r for _, r in cells) + 1
    pitch_x, pitch_y = width + gap, height + label + gap
    tiles = tuple(Tile(name, c * pitch_x, r * pitch_y, width, height)
                  for name, (c, r) in zip(names, cells, strict=True))
    return SheetLayout(columns * pitch_x - gap, rows * pitch_y - gap + footer, tiles, label, footer)

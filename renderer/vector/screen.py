"""A mesh projected for one view, and the runs of edges the visibility finds on it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from renderer.camera import View
from renderer.triangles import BLOCK
from renderer.types import Faces, Points

Floats = NDArray[np.float64]
Ints = NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class Screen:
    """A mesh projected for one view.

    Attributes
    ----------
    points : (n, 3) float64
        Pixel x, pixel y (row 0 at the top), NDC depth in [-1, 1], per vertex.
    in_front : (n,) bool
        Vertices in front of the eye (clip w > 0); edges touching others are off.
    faces : (f, 3) int32
    """

    points: Floats
    in_front: NDArray[np.bool_]
    faces: Faces

    @staticmethod
    def project(vertices: Points, faces: Faces, view: View) -> Screen:
        m = view.mvp
        homo = vertices.astype(np.float64) @ m[:, :3].T
        homo += m[:, 3]
        in_front = homo[:, 3] > 1e-12
        # x, y, NDC depth into one (n, 3) array, a block of rows at a time: on a mesh of a
        # million vertices the whole-array temporaries (fresh memory each) cost more than the
        # arithmetic; per element the operations are those of the whole-array expressions
        # x = (ndc_x / 2 + 1/2) * width, y = (1/2 - ndc_y / 2) * height, z = ndc_z
        out = np.empty((len(homo), 3))
        for start in range(0, len(homo), BLOCK):
            rows = slice(start, start + BLOCK)
            h = homo[rows]
            safe = np.where(in_front[rows], h[:, 3], 1.0)[:, None]
            ndc = np.divide(h[:, :3], safe, out=out[rows])
            ndc[:, 0] = (ndc[:, 0] * 0.5 + 0.5) * view.width
            ndc[:, 1] = (0.5 - ndc[:, 1] * 0.5) * view.height
        return Screen(out, in_front, faces)

    @staticmethod
    def ends(points: Points, view: View) -> Screen:
        """``points`` (n, 3) of lines of their own (curves crossing faces) projected, no faces."""
        return Screen.project(points, np.zeros((0, 3), np.int32), view)


@dataclass(frozen=True, eq=False)
class Runs:
    """Maximal pieces of edges with one visibility state.

    Attributes
    ----------
    edge : (r,) int64
        Row of the edge list each run lies on; runs in edge order, then along the edge.
    t0, t1 : (r,) float64
        Start and end as fractions of the edge from its first vertex (0 and 1 at vertices).
    visible : (r,) bool
    """

    edge: Ints
    t0: Floats
    t1: Floats
    visible: NDArray[np.bool_]

    def select(self, visible: bool) -> Runs:
        keep = self.visible == visible
        return Runs(self.edge[keep], self.t0[keep], self.t1[keep], self.visible[keep])

    @staticmethod
    def concat(parts: list[tuple[Runs, Ints]]) -> Runs:
        """The runs of several parts of one edge list, each given with the rows (k_i,) of
        the list its own edge numbers stand for, in edge order when the parts are."""
        if not parts:
            return Runs(np.zeros(0, np.int64), np.zeros(0), np.zeros(0), np.zeros(0, bool))
        return Runs(np.concatenate([rows[r.edge] for r, rows in parts]), np.concatenate([r.t0 for r, _ in parts]),
                    np.concatenate([r.t1 for r, _ in parts]), np.concatenate([r.visible for r, _ in parts]))

"""Array aliases shared across the renderer. Shapes are in the comments."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Points = NDArray[np.float32]  # (n, 3) positions
Faces = NDArray[np.int32]  # (f, 3) vertex ids
Edges = NDArray[np.int32]  # (m, 2) vertex ids, rows sorted (v0 < v1)
Normals = NDArray[np.float32]  # (n, 3) unit vectors
Matrix4 = NDArray[np.float64]  # (4, 4), row-major, acts on column vectors
Image = NDArray[np.uint8]  # (h, w, 4) RGBA, row 0 is the top
Mask = NDArray[np.bool_]

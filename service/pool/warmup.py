"""Warm a fresh worker: one small render per preset, so the driver's shader variants
(llvmpipe compiles them at first draw) are built before the worker reports ready."""

from __future__ import annotations

import numpy as np

from api_schemas.presets import PRESETS
from api_schemas.request import RenderRequest
from renderer.engine import Renderer
from renderer.mesh import Mesh

# an octahedron: closed, every edge a crease at the default angle
_VERTICES = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], np.float32)
_FACES = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]], np.int32)
_SIZE = 64


def warm_up(renderer: Renderer) -> None:
    mesh = Mesh(vertices=_VERTICES, faces=_FACES, content_hash="warmup", source_format="obj")
    prepared = renderer.prepare(mesh)
    for name in PRESETS:
        request = RenderRequest.model_validate({"preset": name, "output": {"width": _SIZE, "height": _SIZE}})
        renderer.run(prepared, request).encode()
    renderer.forget("warmup")

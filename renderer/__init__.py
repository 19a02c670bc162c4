"""inkmesh's rendering library: mesh in, image out. No HTTP here.

>>> from renderer import load_mesh, render
>>> png = render(load_mesh(open("bunny.obj", "rb").read(), "bunny.obj"), RenderRequest())

``render`` uses one :class:`Renderer` per process, created on first use (never at import).
Long-lived programs (workers) make their own ``Renderer`` and keep it.
"""

from __future__ import annotations

from api_schemas.request import RenderRequest
from renderer.engine import Renderer
from renderer.errors import InkmeshError, LimitExceeded, MeshError, RenderError, RenderTimeout, UnsupportedFormat
from renderer.mesh import Mesh, load_mesh
from renderer.result import RenderResult

__all__ = [
    "InkmeshError", "LimitExceeded", "Mesh", "MeshError", "RenderError", "RenderRequest",
    "RenderResult", "RenderTimeout", "Renderer", "UnsupportedFormat", "default_renderer",
    "load_mesh", "render",
]

_default: Renderer | None = None


def default_renderer() -> Renderer:
    """This process's renderer, made on first call."""
    global _default
    if _default is None:
        _default = Renderer()
    return _default


def render(mesh: Mesh, request: RenderRequest | None = None) -> bytes:
    """Render ``mesh`` as ``request`` says and return PNG bytes (provenance in tEXt 'inkmesh')."""
    r = default_renderer()
    return r.render(r.prepare(mesh), request or RenderRequest()).png()

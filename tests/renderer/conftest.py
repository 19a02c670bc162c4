"""GL fixtures: one Renderer (one EGL context) for the session, GL error state checked
around every test that uses it (as moderngl's own conftest does)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.prepared import PreparedMesh


@pytest.fixture(scope="session")
def session_renderer() -> Iterator[Renderer]:
    r = Renderer(cache_size=32)
    yield r
    r.close()


@pytest.fixture
def renderer(session_renderer: Renderer) -> Iterator[Renderer]:
    ctx = session_renderer.ctx
    with session_renderer.current:  # glGetError asks the current context: make it ours
        assert ctx.error == "GL_NO_ERROR", "GL error left over before the test"
    yield session_renderer
    with session_renderer.current:
        assert ctx.error == "GL_NO_ERROR", "the test left a GL error"


class Scene:
    """Render helper bound to one prepared mesh."""

    def __init__(self, renderer: Renderer, prepared: PreparedMesh) -> None:
        self.renderer = renderer
        self.prepared = prepared

    def render(self, params: dict[str, Any]) -> tuple[np.ndarray, dict[str, Any]]:
        result = self.renderer.render(self.prepared, RenderRequest.model_validate(params))
        return result.image, result.provenance


@pytest.fixture
def scene(renderer: Renderer, meshes_dir: Path):  # type: ignore[no-untyped-def]
    def make(name_or_bytes: str | bytes, fmt: str = "obj") -> Scene:
        if isinstance(name_or_bytes, bytes):
            return Scene(renderer, renderer.load(name_or_bytes, fmt))
        path = meshes_dir / name_or_bytes
        return Scene(renderer, renderer.load(path.read_bytes(), path.name))

    return make

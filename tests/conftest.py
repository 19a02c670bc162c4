"""Shared fixtures. ``tests/`` itself is on ``sys.path`` (pytest's prepend import mode puts
a conftest's folder there), so test modules import helpers as ``from meshgen import ...``."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def meshes_dir() -> Path:
    """The shared sample meshes, ``shared/meshes`` beside the checkout (as in CI)."""
    path = Path(__file__).resolve().parents[1].parent / "shared" / "meshes"
    if not path.is_dir():
        pytest.fail(f"sample meshes not found at {path}: check out shared/ beside the repository")
    return path

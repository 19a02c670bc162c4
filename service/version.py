"""inkmesh's installed version (for ETags and OpenAPI)."""

from __future__ import annotations

from functools import cache
from importlib.metadata import PackageNotFoundError, version


@cache
def package_version() -> str:
    try:
        return version("inkmesh")
    except PackageNotFoundError:
        return "0"

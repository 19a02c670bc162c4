"""What a render carries about itself, so it can be reproduced and its pixels mapped to 3D."""

from __future__ import annotations

import json
from functools import cache
from importlib import metadata
from typing import Any

from api_schemas.request import RenderRequest
from renderer.camera import View
from renderer.gl.context import GLInfo


@cache
def package_version() -> str:
    """inkmesh's installed version (read once: importlib.metadata parses the METADATA file,
    ~1.4 ms, which every view of a turntable paid)."""
    try:
        return metadata.version("inkmesh")
    except metadata.PackageNotFoundError:
        return "0+unknown"


def _matrix(m: Any) -> list[list[float]]:
    return [[round(float(x), 9) for x in row] for row in m]


def provenance(request: RenderRequest, view: View, info: GLInfo) -> dict[str, Any]:
    """JSON-ready: the resolved request, row-major view and projection (mesh coordinates to
    clip space: ``clip = projection @ view @ [x, y, z, 1]``), GL renderer, package version."""
    return {
        "request": request.model_dump(mode="json"),
        "view": _matrix(view.view),
        "projection": _matrix(view.proj),
        "renderer": info.renderer,
        "gl_version": info.version,
        "version": package_version(),
    }


def provenance_json(p: dict[str, Any]) -> str:
    """Provenance as compact JSON with sorted keys (deterministic: same render, same text)."""
    return json.dumps(p, sort_keys=True, separators=(",", ":"))

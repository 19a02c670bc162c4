"""The web front end at ``/``: the files Vite built from ``web/`` (``INKMESH_WEB_DIR``).

``GET /`` is the page, ``/assets/*`` its hashed scripts and styles (cached for a year, the
name changes with the content). Routes, not a mount at ``/``: unknown paths stay the API's
problem+json 404s. Nothing is served when the directory has no ``index.html``.
"""

from __future__ import annotations

import logging
from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import FileResponse
from starlette.responses import Response
from starlette.staticfiles import StaticFiles
from starlette.types import Scope

log = logging.getLogger("inkmesh.service")


class _Assets(StaticFiles):
    """Static files with an immutable one-year cache (Vite puts a content hash in each name)."""

    async def get_response(self, path: str, scope: Scope) -> Response:
        response = await super().get_response(path, scope)
        if response.status_code == 200:
            response.headers["Cache-Control"] = "public, max-age=31536000, immutable"
        return response


def install(app: FastAPI, web_dir: Path | None) -> None:
    """Serve the built front end from ``web_dir`` at ``/``, if it holds an index.html."""
    index = web_dir / "index.html" if web_dir is not None else None
    if web_dir is None or index is None or not index.is_file():
        log.info("inkmesh: no web front end (no index.html in INKMESH_WEB_DIR=%s)", web_dir)
        return

    @app.get("/", include_in_schema=False, response_class=FileResponse)
    async def page() -> FileResponse:
        return FileResponse(index, media_type="text/html", headers={"Cache-Control": "no-cache"})

    if (web_dir / "assets").is_dir():
        app.mount("/assets", _Assets(directory=web_dir / "assets"), name="web-assets")

"""/samples: the sample meshes of ``INKMESH_SAMPLES_DIR``, for the web front end.

Not part of the API (hidden from the OpenAPI document): the UI lists them, fetches one and
uploads it like any other file with ``POST /v1/meshes``. Only regular files directly in the
directory whose extension is a supported mesh format are listed or served; a name is looked
up in that listing, never joined to a path, so nothing outside the directory can be read.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter
from fastapi.responses import FileResponse
from pydantic import BaseModel, Field

from renderer.mesh import supported_formats
from service.deps import SettingsDep
from service.errors import NotFound

router = APIRouter(prefix="/samples", tags=["web"], include_in_schema=False)


class Sample(BaseModel):
    name: str = Field(description="File name, e.g. fandisk.obj.")
    bytes: int = Field(description="File size.")
    url: str = Field(description="Where to GET the file.")


def _files(samples_dir: Path | None) -> dict[str, Path]:
    """File name -> path of every mesh file in ``samples_dir`` (none when unset or missing)."""
    if samples_dir is None or not samples_dir.is_dir():
        return {}
    formats = set(supported_formats())
    return {p.name: p for p in sorted(samples_dir.iterdir())
            if p.is_file() and p.suffix.lower().lstrip(".") in formats}


@router.get("")
async def list_samples(settings: SettingsDep) -> list[Sample]:
    """Every sample mesh, sorted by name; empty when INKMESH_SAMPLES_DIR is unset."""
    return [Sample(name=name, bytes=path.stat().st_size, url=f"/samples/{name}")
            for name, path in _files(settings.samples_dir).items()]


@router.get("/{name}", response_class=FileResponse)
async def get_sample(name: str, settings: SettingsDep) -> FileResponse:
    path = _files(settings.samples_dir).get(name)
    if path is None:
        raise NotFound(f"no sample mesh {name!r}; GET /samples lists them")
    return FileResponse(path, media_type="application/octet-stream", filename=name)

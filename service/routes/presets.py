"""/v1/presets: the named presets, each as the full RenderRequest it stands for."""

from __future__ import annotations

from fastapi import APIRouter

from api_schemas.presets import PRESETS
from api_schemas.request import RenderRequest, preset_request
from service.errors import NotFound
from service.http import openapi

router = APIRouter(prefix="/v1/presets", tags=["presets"])


@router.get("", summary="Every preset")
async def list_presets() -> dict[str, RenderRequest]:
    """Name -> full RenderRequest. A request may name a preset and override any field."""
    return {name: preset_request(name) for name in PRESETS}


@router.get("/{name}", summary="One preset", responses=openapi.errors(404))
async def get_preset(name: str) -> RenderRequest:
    if name not in PRESETS:
        raise NotFound(f"no preset {name!r}; presets: {', '.join(PRESETS)}")
    return preset_request(name)

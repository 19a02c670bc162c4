"""The public contract: pydantic v2 models. OpenAPI is generated from them."""

from api_schemas.camera import Camera, Light
from api_schemas.fill import Fill, FlatFill, GoochFill, LambertFill, NoFill, Specular, ToneCount, ToonFill
from api_schemas.lines import (
    BackfaceFill, BackfaceLines, Boundary, Crease, Halo, Hidden, ImageSpace, Lines, ObjectSpace,
    Offset, Silhouette, TextureSilhouette, Wireframe,
)
from api_schemas.output import Output
from api_schemas.presets import PRESETS, PresetName
from api_schemas.request import RenderRequest, preset_request

__all__ = [
    "BackfaceFill", "BackfaceLines", "Boundary", "Camera", "Crease", "Fill", "FlatFill",
    "GoochFill", "Halo", "Hidden", "ImageSpace", "LambertFill", "Light", "Lines", "NoFill",
    "ObjectSpace", "Offset", "Output", "PRESETS", "PresetName", "RenderRequest", "Silhouette",
    "Specular", "TextureSilhouette", "ToneCount", "ToonFill", "Wireframe", "preset_request",
]

"""The public contract: pydantic v2 models, requests and responses. OpenAPI is generated from them."""

from api_schemas.camera import Camera, Light
from api_schemas.fill import Fill, FlatFill, GoochFill, HatchFill, LambertFill, NoFill, Specular, ToneCount, ToonFill
from api_schemas.health import Health, Readiness, WorkerState
from api_schemas.lines import (
    BackfaceFill,
    BackfaceLines,
    Boundary,
    Crease,
    Halo,
    Hidden,
    ImageSpace,
    Intersection,
    LightContour,
    Lines,
    ObjectSpace,
    Offset,
    Silhouette,
    Smooth,
    TextureSilhouette,
    Wireframe,
)
from api_schemas.meshes import MeshInfo, MeshStats
from api_schemas.output import Output
from api_schemas.presets import PRESETS, PresetName
from api_schemas.problems import (
    FieldError,
    Problem,
    UnavailableProblem,
    UnsupportedFormatProblem,
    ValidationProblem,
)
from api_schemas.request import RenderRequest, preset_request
from api_schemas.views import Turntable, ViewCamera

__all__ = [
    "BackfaceFill", "BackfaceLines", "Boundary", "Camera", "Crease", "FieldError", "Fill",
    "FlatFill", "GoochFill", "Halo", "HatchFill", "Health", "Hidden", "ImageSpace", "Intersection", "LambertFill",
    "Light", "LightContour",
    "Lines", "MeshInfo", "MeshStats", "NoFill", "ObjectSpace", "Offset", "Output", "PRESETS",
    "PresetName", "Problem", "Readiness", "RenderRequest", "Silhouette", "Smooth", "Specular",
    "TextureSilhouette", "ToneCount", "ToonFill", "Turntable", "UnavailableProblem", "UnsupportedFormatProblem",
    "ValidationProblem", "ViewCamera", "WorkerState", "Wireframe", "preset_request",
]

"""Contains all the data models used in inputs/outputs"""

from .backface_fill import BackfaceFill
from .backface_lines import BackfaceLines
from .boundary import Boundary
from .camera import Camera
from .camera_projection import CameraProjection
from .crease import Crease
from .depth_thickness import DepthThickness
from .field_error import FieldError
from .flat_fill import FlatFill
from .flat_fill_source import FlatFillSource
from .gooch_fill import GoochFill
from .gooch_fill_source import GoochFillSource
from .halo import Halo
from .hatch_fill import HatchFill
from .hatch_fill_space import HatchFillSpace
from .health import Health
from .hidden import Hidden
from .hidden_level import HiddenLevel
from .hidden_level_mode import HiddenLevelMode
from .hidden_mode import HiddenMode
from .image_space import ImageSpace
from .intersection import Intersection
from .job_progress import JobProgress
from .job_status import JobStatus
from .job_status_error_type_0 import JobStatusErrorType0
from .job_status_state import JobStatusState
from .lambert_fill import LambertFill
from .lambert_fill_source import LambertFillSource
from .light import Light
from .light_contour import LightContour
from .light_space import LightSpace
from .lines import Lines
from .list_presets_response_list_presets import ListPresetsResponseListPresets
from .material_boundary import MaterialBoundary
from .material_summary import MaterialSummary
from .materials import Materials
from .mesh_info import MeshInfo
from .mesh_upload_form import MeshUploadForm
from .no_fill import NoFill
from .object_space import ObjectSpace
from .offset import Offset
from .output import Output
from .output_antialias import OutputAntialias
from .output_background_type_1 import OutputBackgroundType1
from .output_format import OutputFormat
from .output_layout_type_0 import OutputLayoutType0
from .output_page_type_0 import OutputPageType0
from .output_pen_order import OutputPenOrder
from .output_projection_method_type_0 import OutputProjectionMethodType0
from .output_svg_fill import OutputSvgFill
from .output_units import OutputUnits
from .page_size import PageSize
from .part_summary import PartSummary
from .problem import Problem
from .rate_limited_problem import RateLimitedProblem
from .readiness import Readiness
from .readiness_status import ReadinessStatus
from .render_form import RenderForm
from .render_request import RenderRequest
from .render_request_preset_type_0 import RenderRequestPresetType0
from .sketch import Sketch
from .smooth import Smooth
from .specular import Specular
from .stroke_style import StrokeStyle
from .stroke_style_caps import StrokeStyleCaps
from .taper import Taper
from .texture_silhouette import TextureSilhouette
from .textures import Textures
from .title_block import TitleBlock
from .tone_count import ToneCount
from .toon_fill import ToonFill
from .toon_fill_ramp_filter import ToonFillRampFilter
from .toon_fill_source import ToonFillSource
from .turntable import Turntable
from .unavailable_problem import UnavailableProblem
from .unsupported_format_problem import UnsupportedFormatProblem
from .validation_problem import ValidationProblem
from .view_camera import ViewCamera
from .view_camera_projection import ViewCameraProjection
from .wireframe import Wireframe
from .wireframe_method import WireframeMethod
from .worker_state import WorkerState
from .worker_state_state import WorkerStateState

__all__ = (
    "BackfaceFill",
    "BackfaceLines",
    "Boundary",
    "Camera",
    "CameraProjection",
    "Crease",
    "DepthThickness",
    "FieldError",
    "FlatFill",
    "FlatFillSource",
    "GoochFill",
    "GoochFillSource",
    "Halo",
    "HatchFill",
    "HatchFillSpace",
    "Health",
    "Hidden",
    "HiddenLevel",
    "HiddenLevelMode",
    "HiddenMode",
    "ImageSpace",
    "Intersection",
    "JobProgress",
    "JobStatus",
    "JobStatusErrorType0",
    "JobStatusState",
    "LambertFill",
    "LambertFillSource",
    "Light",
    "LightContour",
    "LightSpace",
    "Lines",
    "ListPresetsResponseListPresets",
    "MaterialBoundary",
    "MaterialSummary",
    "Materials",
    "MeshInfo",
    "MeshUploadForm",
    "NoFill",
    "ObjectSpace",
    "Offset",
    "Output",
    "OutputAntialias",
    "OutputBackgroundType1",
    "OutputFormat",
    "OutputLayoutType0",
    "OutputPageType0",
    "OutputPenOrder",
    "OutputProjectionMethodType0",
    "OutputSvgFill",
    "OutputUnits",
    "PageSize",
    "PartSummary",
    "Problem",
    "RateLimitedProblem",
    "Readiness",
    "ReadinessStatus",
    "RenderForm",
    "RenderRequest",
    "RenderRequestPresetType0",
    "Sketch",
    "Smooth",
    "Specular",
    "StrokeStyle",
    "StrokeStyleCaps",
    "Taper",
    "TextureSilhouette",
    "Textures",
    "TitleBlock",
    "ToneCount",
    "ToonFill",
    "ToonFillRampFilter",
    "ToonFillSource",
    "Turntable",
    "UnavailableProblem",
    "UnsupportedFormatProblem",
    "ValidationProblem",
    "ViewCamera",
    "ViewCameraProjection",
    "Wireframe",
    "WireframeMethod",
    "WorkerState",
    "WorkerStateState",
)

"""Line types drawn over the mesh, and how lines meet the surface."""

from __future__ import annotations

from typing import Annotated, Literal, Self

from pydantic import Field, model_validator

from api_schemas.base import Color, Degrees, Pixels, Strict


class Taper(Strict):
    """Width going to 0 toward a stroke's ends."""

    start: Annotated[float, Field(ge=0, le=4096)] = Field(0.0, description="Pixels of length from the start.")
    end: Annotated[float, Field(ge=0, le=4096)] = Field(0.0, description="Pixels of length to the end.")


class DepthThickness(Strict):
    """Width multipliers at the mesh's nearest and farthest points (linear in depth between)."""

    near: Annotated[float, Field(ge=0, le=8)] = 1.0
    far: Annotated[float, Field(ge=0, le=8)] = 1.0


class Sketch(Strict):
    """Freestyle-like spatial noise: each pass offset across the stroke by deterministic
    low-frequency noise, the passes drawn over each other."""

    amplitude: Annotated[float, Field(gt=0, le=64)] = Field(1.5, description="Largest offset in pixels.")
    wavelength: Annotated[float, Field(gt=0, le=4096)] = Field(40.0, description="Pixels along the stroke per wave.")
    passes: Annotated[int, Field(ge=1, le=8)] = 2
    seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = 0


class StrokeStyle(Strict):
    """How a line type's chained strokes are drawn along their length. Any style draws the
    strokes from the vector drawing (visibility, chaining), for PNG rasterized from it."""

    taper: Taper | None = None
    thickness_by_depth: DepthThickness | None = None
    dash: Annotated[list[Annotated[float, Field(gt=0, le=1024)]], Field(min_length=1, max_length=8)] | None = Field(
        None, description="Dash pattern along each stroke in pixels: on, off, on, … (repeated).")
    caps: Literal["round", "butt", "square"] = "round"
    opacity: Annotated[float, Field(gt=0, le=1)] = 1.0
    sketch: Sketch | None = None


class LineStyle(Strict):
    enabled: bool = Field(True, description="Draw this line type.")
    width: Pixels = Field(1.5, description="Line width in output pixels.")
    color: Color = Field("#000000", description="Line color (CSS hex; #rrggbbaa for translucent).")
    stroke: StrokeStyle | None = Field(
        None, description="Stroke style along the chained strokes; none: the fast GPU lines.")


class ObjectSpace(LineStyle):
    """Every manifold edge between a front- and a back-facing face, per frame."""

    method: Literal["object_space"] = "object_space"
    width: Pixels = 2.5


class Smooth(LineStyle):
    """The zero set of n·v interpolated across each face from the smooth vertex normals
    (Hertzmann & Zorin 2000): one segment per face crossing it, chained; no zig-zag along
    mesh edges on scanned surfaces. Hard-edged (CAD) meshes have averaged normals at their
    creases: use ``object_space`` there."""

    method: Literal["smooth"] = "smooth"
    width: Pixels = 2.5


class TextureSilhouette(LineStyle):
    """Sphere-map texture indexed by the view-space normal: dark where n·v → 0 (mipmapped)."""

    method: Literal["texture"] = "texture"
    width: Pixels = 2.5


class BackfaceLines(LineStyle):
    """Front faces, then back faces drawn as lines of ``width`` with polygon offset."""

    method: Literal["backface_lines"] = "backface_lines"
    width: Pixels = 2.5


class BackfaceFill(LineStyle):
    """Inverted hull: back faces filled in ``color``, pushed toward the viewer."""

    method: Literal["backface_fill"] = "backface_fill"
    width: Pixels = 2.5
    offset: Annotated[float, Field(gt=0, le=64)] | None = Field(
        None,
        description="Push of the back faces in pixels; controls the thickness. Default: width.",
    )


class ImageSpace(LineStyle):
    """Edges from depth and normal discontinuities of the rendered buffers."""

    method: Literal["image_space"] = "image_space"
    width: Pixels = 2.5
    depth_threshold: Annotated[float, Field(gt=0, le=1)] = Field(
        0.02, description="Depth jump, as a fraction of the bounding-sphere diameter."
    )
    normal_threshold: Degrees = Field(50.0, description="Normal change between neighbours.")


Silhouette = Annotated[
    ObjectSpace | Smooth | TextureSilhouette | BackfaceLines | BackfaceFill | ImageSpace,
    Field(discriminator="method"),
]


class Crease(LineStyle):
    angle: Degrees = Field(
        60.0,
        description="Edges whose two face normals differ by more than this angle "
        "(0° = flat; Blender's 'crease angle' is 180° minus this).",
    )


class Boundary(LineStyle):
    """Edges with a single face (holes, open borders)."""


class MaterialBoundary(LineStyle):
    """Edges between faces of different materials or parts (Blender's "material borders")."""

    enabled: bool = False


class Intersection(LineStyle):
    """Where surfaces of the mesh cross: two parts, or a surface through itself (triangle–
    triangle intersections, found once per mesh)."""

    enabled: bool = False


class LightContour(LineStyle):
    """The shadow terminator: where n·l = 0, interpolated across faces from the smooth vertex
    normals like the ``smooth`` silhouette, for the request's ``light``."""

    enabled: bool = False


class Wireframe(LineStyle):
    enabled: bool = False
    width: Pixels = 1.0
    method: Literal["polygon_offset", "stencil", "texture"] = Field(
        "polygon_offset",
        description="How lines win the z conflict with the fill: `polygon_offset` (two passes), "
        "`stencil` (exact, per polygon, slow), `texture` (1D line texture, one pass).",
    )


class HiddenLevel(Strict):
    """The style of hidden lines at one occlusion level."""

    mode: Literal["dashed", "faint"] = Field("dashed", description="`dashed` or `faint` (solid).")
    color: Color = Field("#7f7f7f", description="Line color (CSS hex).")
    width: Pixels = Field(1.0, description="Line width in output pixels.")
    dash: Annotated[float, Field(gt=0, le=256)] = Field(6.0, description="Dash length in pixels.")


MAX_LEVEL = 3  # occlusion levels told apart (four depth layers peeled)


class Hidden(Strict):
    mode: Literal["off", "dashed", "faint", "show"] = Field(
        "off",
        description="`off`: hidden lines removed; `dashed`/`faint`: also drawn in their own style; "
        "`show`: no removal at all (x-ray).",
    )
    color: Color = Field("#7f7f7f", description="Hidden-line color (CSS hex).")
    width: Pixels = Field(1.0, description="Hidden-line width in output pixels.")
    dash: Annotated[float, Field(gt=0, le=256)] = Field(6.0, description="Dash length in pixels.")
    levels: Annotated[int, Field(ge=1, le=MAX_LEVEL)] | None = Field(
        None, description="Draw hidden lines only up to this many surfaces in front of them (1: just "
        "behind the first surface); default: all. Needs mode `dashed` or `faint`.")
    style_by_level: Annotated[list[HiddenLevel], Field(min_length=1, max_length=MAX_LEVEL)] | None = Field(
        None, description="Styles for hidden lines behind 1, 2, … surfaces; deeper ones take the last "
        "(up to `levels`). Needs mode `dashed` or `faint`.")

    @model_validator(mode="after")
    def _levels_need_drawn_hidden_lines(self) -> Self:
        if (self.levels is not None or self.style_by_level is not None) and self.mode not in ("dashed", "faint"):
            raise ValueError(f"hidden.levels and hidden.style_by_level select hidden lines to draw; "
                             f"with mode '{self.mode}' none are drawn: use mode 'dashed' or 'faint', or set "
                             "levels and style_by_level to null (a preset such as blueprint sets them)")
        if self.levels is not None and self.style_by_level is not None and len(self.style_by_level) > self.levels:
            raise ValueError(f"hidden.style_by_level has {len(self.style_by_level)} styles but hidden.levels "
                             f"draws {self.levels}: drop the extra styles or raise levels")
        return self


class Halo(Strict):
    width: Annotated[float, Field(ge=0, le=32)] = Field(
        0.0, description="Gap in pixels cut around nearer lines in the lines behind; 0 = off."
    )
    shorten: bool = Field(True, description="Shorten the halo near line endpoints (keeps corners).")


class Offset(Strict):
    """glPolygonOffset(factor, units) used by every method that pushes the fill back."""

    factor: Annotated[float, Field(ge=0, le=16)] = Field(
        1.0,
        description="Depth-slope factor, per pixel of line reach: the fill is pushed back by "
        "factor × slope × (half the widest line + 1 px).",
    )
    units: Annotated[float, Field(ge=0, le=4096)] = Field(
        1.0, description="Constant push in depth-buffer units."
    )


class Lines(Strict):
    silhouette: Silhouette = Field(
        default_factory=ObjectSpace, description="Outline where the surface turns away; `method` picks the technique."
    )
    crease: Crease = Field(default_factory=Crease, description="Sharp edges, found once per mesh.")
    boundary: Boundary = Field(default_factory=Boundary, description="Open borders and holes.")
    material_boundary: MaterialBoundary = Field(
        default_factory=MaterialBoundary,
        description="Where two materials or two parts of the asset meet, found once per mesh.")
    intersection: Intersection = Field(
        default_factory=Intersection, description="Where surfaces cross, found once per mesh.")
    light_contour: LightContour = Field(
        default_factory=LightContour, description="The shadow terminator (n·l = 0) of the request's light.")
    wireframe: Wireframe = Field(default_factory=Wireframe, description="Every triangle edge.")
    hidden: Hidden = Field(default_factory=Hidden, description="What happens to lines behind the surface.")
    halo: Halo = Field(default_factory=Halo, description="Gaps cut in lines that pass behind nearer lines.")
    offset: Offset = Field(default_factory=Offset, description="How far the fill is pushed behind the lines.")

    @model_validator(mode="after")
    def _strokes_are_drawn_from_edges(self) -> Self:
        styled = [name for name in ("silhouette", "crease", "boundary", "material_boundary", "intersection",
                                    "light_contour", "wireframe") if getattr(self, name).stroke is not None]
        if not styled:
            return self
        if "silhouette" in styled and not isinstance(self.silhouette, ObjectSpace | Smooth):
            raise ValueError(f"lines.silhouette.stroke styles the strokes of edge silhouettes; method "
                             f"'{self.silhouette.method}' is a raster pass: use 'object_space' or 'smooth'")
        if "wireframe" in styled and self.wireframe.method != "polygon_offset":
            raise ValueError("lines.wireframe.stroke needs method 'polygon_offset' (the others draw in the fill pass)")
        if self.halo.width > 0:
            raise ValueError(f"lines.halo cuts lines in the depth buffer, which styled strokes ({', '.join(styled)}) "
                             "are not drawn through: set halo.width to 0 or drop the stroke styles")
        return self

"""The frame plan: what one view of one request draws, resolved once, for both pipelines.

:func:`plan_frame` is the one place a request is read for drawing. It turns (prepared mesh,
request, view) into a frozen :class:`FramePlan`: the surface pass and its polygon offset,
the line sets with their widths in the target's pixels, the hidden-line treatment as
booleans, the halo. The raster pipeline (``renderer/raster/frame.py``) draws a plan; the
vector pipeline (``renderer/vector/drawing.py``) traces one. Nothing downstream rewrites
the request or compares its strings.

Widths are *target* pixels: output pixels × ``scale`` (the raster target's supersampling
factor; 1 for the vector drawing, which is in output pixels).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from api_schemas.fill import Fill, FlatFill, GoochFill, HatchFill, LambertFill, NoFill, ToonFill
from api_schemas.lines import (
    BackfaceFill,
    Halo,
    Hidden,
    HiddenLevel,
    LineStyle,
    ObjectSpace,
    Offset,
    Silhouette,
    Smooth,
    StrokeStyle,
)
from api_schemas.output import UNITS_PER_INCH, Output, page_size
from api_schemas.request import RenderRequest
from renderer.camera import View, light_direction
from renderer.linesets import LineKind, line_sets
from renderer.prepared import PreparedMesh
from renderer.style import RGBA, background_rgba, rgba
from renderer.types import Edges, Points


@dataclass(frozen=True)
class PolygonOffset:
    """glPolygonOffset(factor, units): a GL value, not bounded like the request's ``Offset``."""

    factor: float
    units: float

    @staticmethod
    def of(offset: Offset) -> PolygonOffset:
        return PolygonOffset(offset.factor, offset.units)


@dataclass(frozen=True)
class Ink:
    """A resolved line style: width in target pixels, the requested CSS color and its floats."""

    width: float
    color: str
    rgba: RGBA

    @staticmethod
    def of(style: LineStyle | Hidden | HiddenLevel, scale: int) -> Ink:
        return Ink(style.width * scale, style.color, rgba(style.color))


@dataclass(frozen=True, eq=False)
class LinePlan:
    """One line type: its edges and ink.

    ``points``/``faces``: lines that cross faces (smooth contours) have endpoints of their
    own, and name the faces they lie on for visibility.

    ``by_lines``: its visible edges are drawn by the line pass; False for the wireframe whose
    surface pass (stencil, texture) draws the visible lines itself.
    """

    kind: LineKind
    edges: Edges  # (k, 2) int32 vertex ids
    ink: Ink
    cache_key: tuple[object, ...] | None  # set when the edges do not depend on the view
    by_lines: bool = True
    points: Points | None = None  # (n, 3) float32 the edges index; None: the mesh's vertices
    faces: NDArray[np.int32] | None = None  # (k, 2) each edge's own faces; None: the mesh edge's
    stroke: StrokeStyle | None = None  # styled: drawn from the vector drawing (PNG and SVG)


@dataclass(frozen=True)
class LevelPlan:
    """Hidden lines behind ``lo`` to ``hi`` surfaces (occlusion levels), in ``ink`` with
    ``dash`` (target pixels, 0 = solid)."""

    lo: int
    hi: int
    ink: Ink
    dash: float


DEEPEST = 99  # ``LevelPlan.hi`` for "and every deeper level"


@dataclass(frozen=True)
class HiddenPlan:
    """``removed``: lines behind the surface are removed (every mode but ``show``);
    ``drawn``: they are drawn again in ``ink`` (``dashed``, ``faint``); ``dash``: dash
    length in target pixels, 0 for solid (``faint``). ``levels``: drawn only at these
    occlusion levels, each in its style (``hidden.levels``, ``style_by_level``); empty: every
    hidden line in ``ink``."""

    removed: bool
    drawn: bool
    ink: Ink
    dash: float
    levels: tuple[LevelPlan, ...] = ()


@dataclass(frozen=True)
class HaloPlan:
    width: float  # target pixels cut either side of a nearer line
    shorten: bool  # shorten the cut at the drawing's corners

    def thickness(self, line_width: float) -> float:
        """Width of the cut (the thick depth-only line) around a line of ``line_width``."""
        return line_width + 2 * self.width


@dataclass(frozen=True, eq=False)
class HatchPlan:
    """A hatch fill resolved per band (band 0 the darkest), in target pixels.

    ``spacing``: (bands,) float64 target pixels between lines, 0 = blank band; ``angle``:
    (bands,) float64 radians; ``crossed``: (bands,) bool, a second direction at angle + 90°;
    ``paper``: what shows between the lines (the clear color, premultiplied); ``object``: lines
    are plane sections of the model (``space = object``); ``center``: (3,) the mesh's centre
    and ``object_per_pixel`` the model units one target pixel spans there, which turn the
    pixel spacing into the planes' spacing.
    """

    bands: int
    spacing: np.ndarray
    angle: np.ndarray
    crossed: np.ndarray
    ink: Ink
    paper: RGBA
    object: bool
    center: np.ndarray
    object_per_pixel: float


def hatch_plan(fill: HatchFill, prepared: PreparedMesh, view: View, *, scale: int, paper: RGBA) -> HatchPlan:
    """Per-band spacing, angles and crossing of ``fill``; its defaults: the lightest band
    blank, band k spaced 4 × width × 1.5^k, every band at 45°."""
    n = fill.bands
    k = np.arange(n)
    default = np.where(k == n - 1, 0.0, 4.0 * fill.width * 1.5 ** k)
    spacing = np.asarray(fill.spacing, np.float64) if fill.spacing is not None else default
    angles = np.asarray(fill.angles, np.float64) if fill.angles is not None else np.full(n, 45.0)
    # model units per target pixel at the centre: d(pixel x)/d(model x) = P[0,0] / w · (W/2)
    clip = view.mvp @ np.append(prepared.center, 1.0)
    per_unit = view.proj[0, 0] / max(float(clip[3]), 1e-12) * view.width * scale / 2
    return HatchPlan(
        bands=n, spacing=spacing * scale, angle=np.radians(angles), crossed=k < fill.cross_from,
        ink=Ink(fill.width * scale, fill.color, rgba(fill.color)), paper=paper,
        object=fill.space == "object", center=np.asarray(prepared.center, np.float64),
        object_per_pixel=1.0 / max(per_unit, 1e-30),
    )


SurfaceMethod = Literal["fill", "stencil_wireframe", "texture_wireframe", "none"]


@dataclass(frozen=True)
class SurfacePlan:
    """The surface pass. ``fill``: the shading (``NoFill`` writes depth only);
    ``writes_depth``: False under ``hidden.mode = show``; ``offset``: the fill's push behind
    the lines; ``wire``: the wireframe ink of the stencil and texture methods; ``asset``: the
    color comes from the asset (``fill.source``), not from the fill's uniform color."""

    method: SurfaceMethod
    fill: Fill
    writes_depth: bool
    offset: PolygonOffset
    wire: Ink | None = None
    asset: bool = False
    smoothing: int = 0  # shading-normal diffusion steps (lit fills)
    hatch: HatchPlan | None = None


@dataclass(frozen=True)
class SilhouettePass:
    """A silhouette method that is a raster pass of its own (not ``object_space``).

    ``ink``: width in target pixels; ``push``: the inverted hull's offset in target pixels
    (``backface_fill``; ``style.offset``, by default its width).
    """

    style: Silhouette
    ink: Ink
    push: float


@dataclass(frozen=True, eq=False)
class FramePlan:
    view: View
    light: np.ndarray  # (3,) float32 unit, toward the light, view space
    scale: int  # target pixels per output pixel
    clear: RGBA  # the target's clear color (transparent: zeros, blending premultiplies)
    background: str  # the request's background: CSS hex or "transparent"
    surface: SurfacePlan
    silhouette_pass: SilhouettePass | None
    line_offset: PolygonOffset  # the request's ``lines.offset`` (passes over the fill)
    lines: tuple[LinePlan, ...]  # drawing order, silhouettes last
    hidden: HiddenPlan
    halo: HaloPlan | None


def plan_frame(prepared: PreparedMesh, request: RenderRequest, view: View, *, scale: int = 1,
               vector: bool = False) -> FramePlan:
    """The plan of one frame of ``request`` seen through ``view`` at ``scale``.

    ``vector``: the plan the SVG drawing traces. Its silhouettes are the object-space edges
    whatever the raster ``method`` (texture, back-face and image-space silhouettes are
    raster techniques), in the method's width and color; ``smooth`` contours in both.
    """
    lines = request.lines
    light = light_direction(request.light, view)
    silhouette = lines.silhouette
    edge_silhouette = silhouette.enabled and (vector or isinstance(silhouette, ObjectSpace | Smooth))
    h = lines.hidden
    hidden = HiddenPlan(removed=h.mode != "show", drawn=h.mode in ("dashed", "faint"),
                        ink=Ink.of(h, scale), dash=h.dash * scale if h.mode == "dashed" else 0.0,
                        levels=level_plans(h, scale))
    wire = lines.wireframe
    surface_wire = wire.enabled and wire.method != "polygon_offset" and hidden.removed
    plans = tuple(
        LinePlan(s.kind, s.edges, Ink.of(s.style, scale), s.cache_key,
                 by_lines=not (s.kind == "wireframe" and surface_wire), points=s.points, faces=s.faces,
                 stroke=s.style.stroke)
        for s in line_sets(prepared, lines, view, light, silhouette=silhouette if edge_silhouette else None)
    )
    method: SurfaceMethod = "fill"
    if surface_wire:
        method = "stencil_wireframe" if wire.method == "stencil" else "texture_wireframe"
    elif not hidden.removed and isinstance(request.fill, NoFill):
        method = "none"
    surface = SurfacePlan(method, request.fill, writes_depth=hidden.removed,
                          offset=fill_offset(lines.offset, plans),
                          wire=Ink.of(wire, scale) if surface_wire else None,
                          asset=asset_colors(prepared, request.fill), smoothing=smoothing_of(request.fill),
                          hatch=_hatch(prepared, request.fill, view, scale, background_rgba(request.output.background)))
    passes = None
    if silhouette.enabled and not edge_silhouette:
        push = silhouette.offset if isinstance(silhouette, BackfaceFill) and silhouette.offset else silhouette.width
        passes = SilhouettePass(silhouette, Ink.of(silhouette, scale), push * scale)
    return FramePlan(
        view=view, light=light, scale=scale,
        clear=background_rgba(request.output.background), background=request.output.background,
        surface=surface, silhouette_pass=passes, line_offset=PolygonOffset.of(lines.offset),
        lines=plans, hidden=hidden, halo=halo_plan(lines.halo, scale),
    )


def smoothing_of(fill: Fill) -> int:
    """The lit fills' ``smoothing`` (0 for flat and none, which have no shading normals)."""
    return fill.smoothing if isinstance(fill, (LambertFill, ToonFill, GoochFill)) else 0


def asset_colors(prepared: PreparedMesh, fill: Fill) -> bool:
    """Whether ``fill`` shades with the asset's colors: ``source`` asset, or auto on a mesh
    that has colors of its own (the fills with a ``source``: flat, lambert, toon, gooch)."""
    if not isinstance(fill, (FlatFill, LambertFill, ToonFill, GoochFill)):
        return False
    return fill.source == "asset" or (fill.source == "auto" and prepared.has_colors)


def _hatch(prepared: PreparedMesh, fill: Fill, view: View, scale: int, paper: RGBA) -> HatchPlan | None:
    return hatch_plan(fill, prepared, view, scale=scale, paper=paper) if isinstance(fill, HatchFill) else None


def plan_fill_layer(prepared: PreparedMesh, request: RenderRequest, fill: Fill, view: View, *, scale: int,
                    asset: bool = False, background: str = "transparent") -> FramePlan:
    """The surface of ``request`` alone, shaded by ``fill``, on ``background`` (transparent:
    the fill layer under an SVG's lines; an opaque colour where only the surface's own
    colours are read back, which spares the un-premultiplying). Nothing else is drawn; depth
    is written as usual, pushed by the default offset (there are no lines to keep clear of)."""
    offset = Offset()
    off = Hidden()
    return FramePlan(
        view=view, light=light_direction(request.light, view), scale=scale,
        clear=background_rgba(background), background=background,
        surface=SurfacePlan("fill", fill, writes_depth=True, offset=fill_offset(offset, ()), asset=asset,
                            smoothing=smoothing_of(fill),
                            hatch=_hatch(prepared, fill, view, scale, background_rgba(background))),
        silhouette_pass=None, line_offset=PolygonOffset.of(offset), lines=(),
        hidden=HiddenPlan(removed=True, drawn=False, ink=Ink.of(off, scale), dash=0.0), halo=None,
    )


def fill_offset(offset: Offset, lines: tuple[LinePlan, ...]) -> PolygonOffset:
    """The fill's polygon offset: ``factor`` counts per pixel of line reach.

    glPolygonOffset pushes a polygon back by factor × its depth slope per pixel. A line quad
    has the depth of its centre line across its whole width, so over a facet sloping toward
    the viewer it is hidden unless the fill is pushed back by the slope times the quad's
    half width (+1 px feather): the factor is scaled by that reach, for the widest line.
    """
    reach = max((p.ink.width / 2 + 1 for p in lines), default=1.0)
    return PolygonOffset(offset.factor * reach, offset.units)


def level_plans(hidden: Hidden, scale: int) -> tuple[LevelPlan, ...]:
    """``hidden.levels`` and ``style_by_level`` as level ranges: level ``i`` in style ``i``,
    the last style down to ``levels`` (or every level); ``levels`` alone: levels 1 to it in
    the hidden style. Neither: ``()``, today's single hidden pass."""
    deepest = DEEPEST if hidden.levels is None else hidden.levels
    styles = hidden.style_by_level
    if styles is None:
        if hidden.levels is None:
            return ()
        return (LevelPlan(1, deepest, Ink.of(hidden, scale), hidden.dash * scale if hidden.mode == "dashed" else 0.0),)
    return tuple(
        LevelPlan(i + 1, i + 1 if i + 1 < len(styles) else deepest, Ink.of(s, scale),
                  s.dash * scale if s.mode == "dashed" else 0.0)
        for i, s in enumerate(styles)
    )


def halo_plan(halo: Halo, scale: int) -> HaloPlan | None:
    return HaloPlan(halo.width * scale, halo.shorten) if halo.width > 0 else None



MERGE_TOLERANCE = 0.5  # output pixels: path ends this close are joined by pen_order optimize
PEN_SIMPLIFY = 0.1  # output pixels: simplification of merged paths
_DECIMALS = {"px": 2, "mm": 3, "in": 4}  # 0.01 px, 1 µm, 0.1 mil: finer than any pen


@dataclass(frozen=True)
class PagePlan:
    """Where an SVG's drawing (``size`` output pixels) sits on its paper.

    ``width``/``height``: the page in ``unit``; ``scale``: units per output pixel; ``offset``:
    the drawing's top-left corner on the page (centred inside the margins); ``decimals``:
    coordinate precision in that unit; ``optimize``: pen order (merge, simplify, order).
    """

    unit: str
    width: float
    height: float
    scale: float
    offset: tuple[float, float]
    decimals: int
    optimize: bool

    @property
    def identity(self) -> bool:
        """The plain SVG: pixels, its own size, drawing order."""
        return self.unit == "px" and self.scale == 1.0 and self.offset == (0.0, 0.0) and not self.optimize


def page_plan(output: Output) -> PagePlan:
    """The paper of an SVG ``output``: the drawing scaled to fit the page inside the margin
    (uniformly: min of the two ratios) and centred; without a page, its own size in ``units``."""
    w, h = output.width, output.height
    if output.page is None:
        scale = UNITS_PER_INCH[output.units] / 96.0
        pw, ph, off = w * scale, h * scale, (0.0, 0.0)
    else:
        pw, ph = page_size(output.page, output.units)
        m = output.margin
        scale = min((pw - 2 * m) / w, (ph - 2 * m) / h)
        off = ((pw - w * scale) / 2, (ph - h * scale) / 2)
    return PagePlan(output.units, pw, ph, scale, off, _DECIMALS[output.units], output.pen_order == "optimize")

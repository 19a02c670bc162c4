"""Many views of one request: which cameras, the one-view request each renders, the result.

:func:`view_specs` turns ``views``, ``turntable`` or a drawing sheet
(``output.projection_method``) into named cameras; :func:`view_request` is the request one
of them renders, exactly the single-camera request a caller could send (so a sheet's tile
equals that render). :class:`ViewsResult` lays the renders out as ``output.layout`` says.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from api_schemas.camera import Camera
from api_schemas.output import Output
from api_schemas.request import RenderRequest
from renderer.provenance import package_version, provenance_json
from renderer.raster.png import encode_png
from renderer.sheet.animation import MEDIA_TYPES, encode_animation
from renderer.sheet.layout import (
    LABEL_HEIGHT,
    PROJECTION_CELLS,
    TITLE_HEIGHT,
    SheetLayout,
    default_columns,
    grid_cells,
    lay_out,
)
from renderer.sheet.raster import compose
from renderer.types import Image
from renderer.vector.sheet import write_sheet_svg

if TYPE_CHECKING:
    from renderer.result import RenderResult

SPRITE_HEADER = "X-Inkmesh-Sprite"
ISO_ELEVATION = math.degrees(math.atan(1 / math.sqrt(2)))  # 35.26°: the cube's diagonal toward the eye

Progress = Callable[[int, int], None]  # (views done, views in all)


@dataclass(frozen=True)
class ViewSpec:
    name: str
    camera: Camera


def drawing_views(iso: bool) -> list[ViewSpec]:
    """Orthographic front (from +Z), top (from +Y, +X right, -Z up), right (from +X) and
    isometric views: orbit cameras with one margin, so one scale on a sheet of equal tiles."""
    ortho = {"projection": "orthographic"}
    views = [ViewSpec("front", Camera.model_validate({**ortho, "azimuth": 0.0, "elevation": 0.0})),
             ViewSpec("top", Camera.model_validate({**ortho, "azimuth": 0.0, "elevation": 90.0})),
             ViewSpec("right", Camera.model_validate({**ortho, "azimuth": 90.0, "elevation": 0.0}))]
    if iso:
        views.append(ViewSpec("iso", Camera.model_validate({**ortho, "azimuth": 45.0, "elevation": ISO_ELEVATION})))
    return views


def view_specs(request: RenderRequest) -> list[ViewSpec]:
    """The named cameras of a multi-view request, in order."""
    if request.views is not None:
        return [ViewSpec(v.name if v.name is not None else str(i), Camera.model_validate(v.model_dump(exclude={"name"})))
                for i, v in enumerate(request.views)]
    if request.turntable is not None:
        t = request.turntable
        out = []
        for i in range(t.frames):
            azimuth = t.start_azimuth + 360.0 * i / t.frames
            azimuth = azimuth - 360.0 if azimuth > 360 else azimuth
            out.append(ViewSpec(str(i), Camera.model_validate({"azimuth": azimuth, "elevation": t.elevation})))
        return out
    return drawing_views(request.output.iso)


def view_request(request: RenderRequest, camera: Camera) -> RenderRequest:
    """The single-camera request one view renders: ``request`` with ``camera`` and the
    layout options back at their defaults (PNG frames for animations and sprites)."""
    o = request.output
    output = Output.model_validate({"format": "svg" if o.format == "svg" else "png", "layout": "single", "width": o.width,
                                    "height": o.height, "background": o.background,
                                    "antialias": o.antialias, "svg_fill": o.svg_fill})
    return request.model_copy(update={"camera": camera, "views": None, "turntable": None,
                                      "output": output, "preset": None})


def sheet_layout(request: RenderRequest, names: list[str]) -> SheetLayout:
    o = request.output
    if o.projection_method is not None:
        cells = [PROJECTION_CELLS[o.projection_method][n] for n in names]
    else:
        cells = grid_cells(len(names), o.columns or default_columns(len(names), request.layout == "sprite"))
    return lay_out(names, cells, o.width, o.height, gap=o.gap, label=LABEL_HEIGHT if o.labels else 0,
                   footer=TITLE_HEIGHT if o.title_block is not None else 0)


class ViewsResult:
    """The renders of a multi-view request and their layout; :meth:`encode` gives the bytes."""

    def __init__(self, request: RenderRequest, specs: list[ViewSpec], renders: list[RenderResult],
                 info: dict[str, str]) -> None:
        self.request = request
        self.specs = specs
        self.renders = renders
        self.layout = sheet_layout(request, [s.name for s in specs])
        self._sheet: Image | None = None
        self.provenance = self._provenance(info)

    def _provenance(self, info: dict[str, str]) -> dict[str, Any]:
        views = []
        for spec, render, tile in zip(self.specs, self.renders, self.layout.tiles, strict=True):
            p = render.provenance
            entry: dict[str, Any] = {"name": spec.name, "camera": spec.camera.model_dump(mode="json"),
                                     "x": tile.x, "y": tile.y, "width": tile.width, "height": tile.height,
                                     "view": p["view"], "projection": p["projection"]}
            if spec.camera.projection == "orthographic":
                # output pixels per mesh unit: the projection maps half the height to 1
                entry["pixels_per_unit"] = round(p["projection"][1][1] * tile.height / 2, 6)
            views.append(entry)
        return {"request": self.request.model_dump(mode="json"), "width": self.layout.width,
                "height": self.layout.height, "views": views, **info, "version": package_version()}

    @property
    def frames(self) -> list[Image]:
        """Each view's (h, w, 4) uint8 RGBA image, in order."""
        return [r.image for r in self.renders]

    @property
    def image(self) -> Image:
        """The raster sheet (or sprite strip): (H, W, 4) uint8 RGBA (composed once)."""
        if self._sheet is None:
            self._sheet = compose(self.frames, self.layout, self.request.output.background,
                                  title=self.title_block())
        return self._sheet

    def title_block(self) -> str | None:
        """The title block's text: title, scale (pixels per mesh unit), date; None without one."""
        block = self.request.output.title_block
        if block is None:
            return None
        scale = self.provenance["views"][0]["pixels_per_unit"]
        return "   ".join([block.title, f"scale: 1 unit = {scale:.4g} px", *([block.date] if block.date else [])])

    def sprite(self) -> dict[str, Any]:
        """The sprite sidecar: the strip's size and each frame's rectangle and camera."""
        return {"width": self.layout.width, "height": self.layout.height,
                "frames": [{"name": t.name, "x": t.x, "y": t.y, "width": t.width, "height": t.height,
                            "camera": s.camera.model_dump(mode="json", exclude_none=True)}
                           for t, s in zip(self.layout.tiles, self.specs, strict=True)]}

    @property
    def headers(self) -> dict[str, str]:
        """Response headers that belong to the bytes: the sprite's frame rectangles."""
        if self.request.layout != "sprite":
            return {}
        return {SPRITE_HEADER: json.dumps(self.sprite(), sort_keys=True, separators=(",", ":"))}

    def encode(self, *, level: int = 1) -> tuple[bytes, str]:
        o = self.request.output
        text = {"inkmesh": provenance_json(self.provenance)}
        if o.format == "webp" or o.format == "apng":
            return (encode_animation(self.frames, o.format, fps=o.fps, loop=o.loop, text=text, level=level),
                    MEDIA_TYPES[o.format])
        if o.format == "svg":
            drawings = []
            for r in self.renders:
                assert r.drawing is not None
                drawings.append(r.drawing)
            title = f"inkmesh {self.request.layout}: {', '.join(s.name for s in self.specs)}"
            return (write_sheet_svg(drawings, self.layout, title=title, metadata=text["inkmesh"],
                                    background=o.background, title_block=self.title_block()), "image/svg+xml")
        return encode_png(self.image, text=text, level=level), "image/png"

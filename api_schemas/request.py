"""RenderRequest: the one schema the CLI and the HTTP API share."""

from __future__ import annotations

from typing import Annotated, Any, Self

from pydantic import Field, model_validator

from api_schemas.base import Strict
from api_schemas.camera import Camera, Light
from api_schemas.fill import Fill, HatchFill, ToonFill
from api_schemas.lines import Lines
from api_schemas.output import LAYOUT_OPTIONS, Layout, Output
from api_schemas.presets import BASE, PRESETS, PresetName, deep_merge
from api_schemas.views import MAX_VIEWS, Turntable, ViewCamera


class RenderRequest(Strict):
    """Everything that decides a render. Every field has a default; a preset's fields sit
    under the caller's (deep merge), so ``{"preset": "technical", "output": {"width": 512}}``
    is the technical preset at 512 px wide."""

    preset: PresetName | None = Field(
        None, description="Named preset applied under the other fields (see GET /v1/presets)."
    )
    output: Output = Field(default_factory=Output, description="Format, size, background, antialiasing.")
    camera: Camera = Field(default_factory=Camera, description="Where the mesh is seen from.")
    light: Light = Field(default_factory=Light, description="One directional light.")
    fill: Fill = Field(default_factory=ToonFill, description="Surface shading; `mode` picks the model.")
    lines: Lines = Field(default_factory=Lines, description="Line types drawn over the surface.")
    views: Annotated[list[ViewCamera], Field(min_length=1, max_length=MAX_VIEWS)] | None = Field(
        None, description="Several cameras instead of `camera`, each rendered with everything else "
        "of the request (the mesh is prepared once); `output.layout` says how they come back.",
    )
    turntable: Turntable | None = Field(
        None, description="Evenly spaced orbit views all around the mesh instead of `camera`.",
    )

    @model_validator(mode="before")
    @classmethod
    def _apply_preset(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        preset = data.get("preset")
        base = BASE
        if isinstance(preset, str) and preset in PRESETS:
            base = deep_merge(BASE, PRESETS[preset])
        return deep_merge(base, data)

    @model_validator(mode="after")
    def _vector_hatch_is_screen_space(self) -> Self:
        out = self.output
        if isinstance(self.fill, HatchFill) and self.fill.space == "object" and out.format == "svg" \
                and out.svg_fill == "vector":
            raise ValueError("the SVG's vector hatch lines are screen-space: object-space hatching is drawn "
                             "in PNG and as svg_fill 'raster'; set fill.space to 'screen' or output.svg_fill "
                             "to 'raster'")
        return self

    @model_validator(mode="after")
    def _views_are_consistent(self) -> Self:
        sources = self._view_sources()
        if len(sources) > 1:
            raise ValueError(f"{' and '.join(sources)} each give the views: use one")
        if sources and self.camera != Camera():
            raise ValueError(f"camera would be ignored: {sources[0]} gives the cameras (put the "
                             "camera's fields into each view)")
        layout, o = self.layout, self.output
        if sources and layout == "single":
            raise ValueError(f"{sources[0]} gives several views: set output.layout to 'sheet', "
                             "'animation' or 'sprite' (or leave it out)")
        if not sources and layout != "single":
            raise ValueError(f"output.layout {layout!r} lays out several views: give "
                             "views, turntable or output.projection_method")
        if (o.format in ("webp", "apng")) != (layout == "animation"):
            raise ValueError(f"output.format {o.format!r} and output.layout {layout!r} do not go "
                             "together: layout 'animation' is encoded as 'webp' or 'apng', the other "
                             "layouts as 'png' or 'svg'")
        if o.format == "svg" and layout == "sprite":
            raise ValueError("output.layout 'sprite' is a PNG strip: use output.format 'png'")
        fields = type(o).model_fields
        stray = sorted(name for name, layouts in LAYOUT_OPTIONS.items()
                       if getattr(o, name) != fields[name].default and layout not in layouts)
        if stray:
            raise ValueError(f"output.{', output.'.join(stray)} would be ignored under output.layout "
                             f"{layout!r}: " + "; ".join(
                                 f"{n} applies to layout {' or '.join(LAYOUT_OPTIONS[n])}" for n in stray))
        for name in ("iso", "title_block"):
            if getattr(o, name) not in (None, False) and o.projection_method is None:
                raise ValueError(f"output.{name} belongs to a drawing sheet: set output.projection_method")
        if self.views is not None:
            names = [v.name for v in self.views if v.name is not None]
            twice = sorted({n for n in names if names.count(n) > 1})
            if twice:
                raise ValueError(f"views: the name {twice[0]!r} is used twice; view names must differ")
        return self

    def _view_sources(self) -> list[str]:
        return [name for name, given in (("views", self.views is not None),
                                         ("turntable", self.turntable is not None),
                                         ("output.projection_method", self.output.projection_method is not None))
                if given]

    @property
    def layout(self) -> Layout:
        """``output.layout``, or when absent: ``animation`` for an animated format, ``sheet``
        for several views, ``single`` for one camera."""
        if self.output.layout is not None:
            return self.output.layout
        if self.output.format in ("webp", "apng"):
            return "animation"
        return "sheet" if self._view_sources() else "single"

    @property
    def frames(self) -> int:
        """How many views (frames) the request renders: 1 for one camera."""
        if not self.multi_view:
            return 1
        if self.views is not None:
            return len(self.views)
        if self.turntable is not None:
            return self.turntable.frames
        return 4 if self.output.iso else 3

    @property
    def multi_view(self) -> bool:
        """Several views (``views``, ``turntable`` or a drawing sheet), not one ``camera``."""
        return self.layout != "single"


def preset_request(name: str) -> RenderRequest:
    """The full request a preset stands for."""
    return RenderRequest.model_validate({"preset": name})

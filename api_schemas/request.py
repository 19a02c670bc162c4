"""RenderRequest: the one schema the CLI and the HTTP API share."""

from __future__ import annotations

from typing import Any, Self

from pydantic import Field, model_validator

from api_schemas.base import Strict
from api_schemas.camera import Camera, Light
from api_schemas.fill import Fill, HatchFill, ToonFill
from api_schemas.lines import Lines
from api_schemas.output import Output
from api_schemas.presets import BASE, PRESETS, PresetName, deep_merge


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


def preset_request(name: str) -> RenderRequest:
    """The full request a preset stands for."""
    return RenderRequest.model_validate({"preset": name})

from typing import Literal

RenderRequestPresetType0 = Literal[
    "blueprint",
    "engraving",
    "flat",
    "halo",
    "hidden_line",
    "ink",
    "lambert",
    "plotter",
    "sketch",
    "technical",
    "three_view",
    "toon",
    "wireframe",
]

RENDER_REQUEST_PRESET_TYPE_0_VALUES: set[RenderRequestPresetType0] = {
    "blueprint",
    "engraving",
    "flat",
    "halo",
    "hidden_line",
    "ink",
    "lambert",
    "plotter",
    "sketch",
    "technical",
    "three_view",
    "toon",
    "wireframe",
}


def check_render_request_preset_type_0(value: str) -> RenderRequestPresetType0:
    if value in RENDER_REQUEST_PRESET_TYPE_0_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {RENDER_REQUEST_PRESET_TYPE_0_VALUES!r}"
    )

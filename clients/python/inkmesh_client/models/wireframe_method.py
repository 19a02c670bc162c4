from typing import Literal

WireframeMethod = Literal["polygon_offset", "stencil", "texture"]

WIREFRAME_METHOD_VALUES: set[WireframeMethod] = {
    "polygon_offset",
    "stencil",
    "texture",
}


def check_wireframe_method(value: str) -> WireframeMethod:
    if value in WIREFRAME_METHOD_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {WIREFRAME_METHOD_VALUES!r}"
    )

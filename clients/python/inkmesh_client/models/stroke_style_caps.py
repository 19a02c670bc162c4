from typing import Literal

StrokeStyleCaps = Literal["butt", "round", "square"]

STROKE_STYLE_CAPS_VALUES: set[StrokeStyleCaps] = {
    "butt",
    "round",
    "square",
}


def check_stroke_style_caps(value: str) -> StrokeStyleCaps:
    if value in STROKE_STYLE_CAPS_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {STROKE_STYLE_CAPS_VALUES!r}"
    )

from typing import Literal

HatchFillSpace = Literal["object", "screen"]

HATCH_FILL_SPACE_VALUES: set[HatchFillSpace] = {
    "object",
    "screen",
}


def check_hatch_fill_space(value: str) -> HatchFillSpace:
    if value in HATCH_FILL_SPACE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {HATCH_FILL_SPACE_VALUES!r}"
    )

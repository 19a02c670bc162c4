from typing import Literal

LightSpace = Literal["view", "world"]

LIGHT_SPACE_VALUES: set[LightSpace] = {
    "view",
    "world",
}


def check_light_space(value: str) -> LightSpace:
    if value in LIGHT_SPACE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {LIGHT_SPACE_VALUES!r}"
    )

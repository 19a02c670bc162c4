from typing import Literal

HiddenMode = Literal["dashed", "faint", "off", "show"]

HIDDEN_MODE_VALUES: set[HiddenMode] = {
    "dashed",
    "faint",
    "off",
    "show",
}


def check_hidden_mode(value: str) -> HiddenMode:
    if value in HIDDEN_MODE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {HIDDEN_MODE_VALUES!r}"
    )

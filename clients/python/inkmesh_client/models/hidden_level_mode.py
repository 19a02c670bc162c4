from typing import Literal

HiddenLevelMode = Literal["dashed", "faint"]

HIDDEN_LEVEL_MODE_VALUES: set[HiddenLevelMode] = {
    "dashed",
    "faint",
}


def check_hidden_level_mode(value: str) -> HiddenLevelMode:
    if value in HIDDEN_LEVEL_MODE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {HIDDEN_LEVEL_MODE_VALUES!r}"
    )

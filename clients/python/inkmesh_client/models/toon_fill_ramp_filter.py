from typing import Literal

ToonFillRampFilter = Literal["linear", "nearest"]

TOON_FILL_RAMP_FILTER_VALUES: set[ToonFillRampFilter] = {
    "linear",
    "nearest",
}


def check_toon_fill_ramp_filter(value: str) -> ToonFillRampFilter:
    if value in TOON_FILL_RAMP_FILTER_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {TOON_FILL_RAMP_FILTER_VALUES!r}"
    )

from typing import Literal

ToonFillSource = Literal["asset", "auto", "uniform"]

TOON_FILL_SOURCE_VALUES: set[ToonFillSource] = {
    "asset",
    "auto",
    "uniform",
}


def check_toon_fill_source(value: str) -> ToonFillSource:
    if value in TOON_FILL_SOURCE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {TOON_FILL_SOURCE_VALUES!r}"
    )

from typing import Literal

LambertFillSource = Literal["asset", "auto", "uniform"]

LAMBERT_FILL_SOURCE_VALUES: set[LambertFillSource] = {
    "asset",
    "auto",
    "uniform",
}


def check_lambert_fill_source(value: str) -> LambertFillSource:
    if value in LAMBERT_FILL_SOURCE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {LAMBERT_FILL_SOURCE_VALUES!r}"
    )

from typing import Literal

FlatFillSource = Literal["asset", "auto", "uniform"]

FLAT_FILL_SOURCE_VALUES: set[FlatFillSource] = {
    "asset",
    "auto",
    "uniform",
}


def check_flat_fill_source(value: str) -> FlatFillSource:
    if value in FLAT_FILL_SOURCE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {FLAT_FILL_SOURCE_VALUES!r}"
    )

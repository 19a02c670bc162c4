from typing import Literal

GoochFillSource = Literal["asset", "auto", "uniform"]

GOOCH_FILL_SOURCE_VALUES: set[GoochFillSource] = {
    "asset",
    "auto",
    "uniform",
}


def check_gooch_fill_source(value: str) -> GoochFillSource:
    if value in GOOCH_FILL_SOURCE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {GOOCH_FILL_SOURCE_VALUES!r}"
    )

from typing import Literal

OutputUnits = Literal["in", "mm", "px"]

OUTPUT_UNITS_VALUES: set[OutputUnits] = {
    "in",
    "mm",
    "px",
}


def check_output_units(value: str) -> OutputUnits:
    if value in OUTPUT_UNITS_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_UNITS_VALUES!r}"
    )

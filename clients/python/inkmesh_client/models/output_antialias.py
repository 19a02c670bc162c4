from typing import Literal

OutputAntialias = Literal[1, 2, 4]

OUTPUT_ANTIALIAS_VALUES: set[OutputAntialias] = {
    1,
    2,
    4,
}


def check_output_antialias(value: int) -> OutputAntialias:
    if value in OUTPUT_ANTIALIAS_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_ANTIALIAS_VALUES!r}"
    )

from typing import Literal

OutputFormat = Literal["apng", "png", "svg", "webp"]

OUTPUT_FORMAT_VALUES: set[OutputFormat] = {
    "apng",
    "png",
    "svg",
    "webp",
}


def check_output_format(value: str) -> OutputFormat:
    if value in OUTPUT_FORMAT_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_FORMAT_VALUES!r}"
    )

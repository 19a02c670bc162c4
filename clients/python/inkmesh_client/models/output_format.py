from typing import Literal

OutputFormat = Literal["png", "svg"]

OUTPUT_FORMAT_VALUES: set[OutputFormat] = {
    "png",
    "svg",
}


def check_output_format(value: str) -> OutputFormat:
    if value in OUTPUT_FORMAT_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_FORMAT_VALUES!r}"
    )

from typing import Literal

OutputSvgFill = Literal["none", "raster", "vector"]

OUTPUT_SVG_FILL_VALUES: set[OutputSvgFill] = {
    "none",
    "raster",
    "vector",
}


def check_output_svg_fill(value: str) -> OutputSvgFill:
    if value in OUTPUT_SVG_FILL_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_SVG_FILL_VALUES!r}"
    )

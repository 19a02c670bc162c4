from typing import Literal

OutputLayoutType0 = Literal["animation", "sheet", "single", "sprite"]

OUTPUT_LAYOUT_TYPE_0_VALUES: set[OutputLayoutType0] = {
    "animation",
    "sheet",
    "single",
    "sprite",
}


def check_output_layout_type_0(value: str) -> OutputLayoutType0:
    if value in OUTPUT_LAYOUT_TYPE_0_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_LAYOUT_TYPE_0_VALUES!r}"
    )

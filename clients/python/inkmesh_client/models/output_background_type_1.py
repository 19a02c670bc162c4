from typing import Literal

OutputBackgroundType1 = Literal["transparent"]

OUTPUT_BACKGROUND_TYPE_1_VALUES: set[OutputBackgroundType1] = {
    "transparent",
}


def check_output_background_type_1(value: str) -> OutputBackgroundType1:
    if value in OUTPUT_BACKGROUND_TYPE_1_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_BACKGROUND_TYPE_1_VALUES!r}"
    )

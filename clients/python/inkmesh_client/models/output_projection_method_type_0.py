from typing import Literal

OutputProjectionMethodType0 = Literal["first_angle", "third_angle"]

OUTPUT_PROJECTION_METHOD_TYPE_0_VALUES: set[OutputProjectionMethodType0] = {
    "first_angle",
    "third_angle",
}


def check_output_projection_method_type_0(value: str) -> OutputProjectionMethodType0:
    if value in OUTPUT_PROJECTION_METHOD_TYPE_0_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_PROJECTION_METHOD_TYPE_0_VALUES!r}"
    )

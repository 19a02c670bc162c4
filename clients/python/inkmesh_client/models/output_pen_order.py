from typing import Literal

OutputPenOrder = Literal["none", "optimize"]

OUTPUT_PEN_ORDER_VALUES: set[OutputPenOrder] = {
    "none",
    "optimize",
}


def check_output_pen_order(value: str) -> OutputPenOrder:
    if value in OUTPUT_PEN_ORDER_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_PEN_ORDER_VALUES!r}"
    )

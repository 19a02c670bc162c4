from typing import Literal

OutputPageType0 = Literal["A3", "A4", "letter"]

OUTPUT_PAGE_TYPE_0_VALUES: set[OutputPageType0] = {
    "A3",
    "A4",
    "letter",
}


def check_output_page_type_0(value: str) -> OutputPageType0:
    if value in OUTPUT_PAGE_TYPE_0_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {OUTPUT_PAGE_TYPE_0_VALUES!r}"
    )

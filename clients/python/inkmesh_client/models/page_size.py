from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="PageSize")


@_attrs_define
class PageSize:
    """A page of any size, portrait or landscape, in ``output.units``.

    Attributes:
        width (float): In `output.units`.
        height (float): In `output.units`.
    """

    width: float
    height: float

    def to_dict(self) -> dict[str, Any]:
        width = self.width

        height = self.height

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "width": width,
                "height": height,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        width = d.pop("width")

        height = d.pop("height")

        page_size = cls(
            width=width,
            height=height,
        )

        return page_size

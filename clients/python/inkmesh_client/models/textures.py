from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Textures")


@_attrs_define
class Textures:
    """
    Attributes:
        count (int | Unset): Distinct base color textures. Default: 0.
        sizes (list[list[int]] | Unset): [width, height] of each, pixels.
    """

    count: int | Unset = 0
    sizes: list[list[int]] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        sizes: list[list[int]] | Unset = UNSET
        if not isinstance(self.sizes, Unset):
            sizes = []
            for sizes_item_data in self.sizes:
                sizes_item = sizes_item_data

                sizes.append(sizes_item)

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if count is not UNSET:
            field_dict["count"] = count
        if sizes is not UNSET:
            field_dict["sizes"] = sizes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        count = d.pop("count", UNSET)

        _sizes = d.pop("sizes", UNSET)
        sizes: list[list[int]] | Unset = UNSET
        if _sizes is not UNSET:
            sizes = []
            for sizes_item_data in _sizes:
                sizes_item = cast(list[int], sizes_item_data)

                sizes.append(sizes_item)

        textures = cls(
            count=count,
            sizes=sizes,
        )

        return textures

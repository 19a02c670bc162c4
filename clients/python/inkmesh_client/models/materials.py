from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.material_summary import MaterialSummary


T = TypeVar("T", bound="Materials")


@_attrs_define
class Materials:
    """
    Attributes:
        count (int | Unset): Materials used by at least one face. Default: 0.
        items (list[MaterialSummary] | Unset):
    """

    count: int | Unset = 0
    items: list[MaterialSummary] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        items: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.items, Unset):
            items = []
            for items_item_data in self.items:
                items_item = items_item_data.to_dict()
                items.append(items_item)

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if count is not UNSET:
            field_dict["count"] = count
        if items is not UNSET:
            field_dict["items"] = items

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.material_summary import MaterialSummary

        d = dict(src_dict)
        count = d.pop("count", UNSET)

        _items = d.pop("items", UNSET)
        items: list[MaterialSummary] | Unset = UNSET
        if _items is not UNSET:
            items = []
            for items_item_data in _items:
                items_item = MaterialSummary.from_dict(items_item_data)

                items.append(items_item)

        materials = cls(
            count=count,
            items=items,
        )

        return materials

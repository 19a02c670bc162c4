from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="TitleBlock")


@_attrs_define
class TitleBlock:
    """The band under a drawing sheet: title, the shared scale, and a date if given.

    Attributes:
        title (str): The drawing's title, e.g. the mesh's name.
        date (None | str | Unset): ISO date (YYYY-MM-DD) printed in the block; none: no date (inkmesh never stamps the
            current date, so one request keeps giving the same bytes).
    """

    title: str
    date: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        title = self.title

        date: None | str | Unset
        if isinstance(self.date, Unset):
            date = UNSET
        else:
            date = self.date

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "title": title,
            }
        )
        if date is not UNSET:
            field_dict["date"] = date

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        title = d.pop("title")

        def _parse_date(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        date = _parse_date(d.pop("date", UNSET))

        title_block = cls(
            title=title,
            date=date,
        )

        return title_block

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Halo")


@_attrs_define
class Halo:
    """
    Attributes:
        width (float | Unset): Gap in pixels cut around nearer lines in the lines behind; 0 = off. Default: 0.0.
        shorten (bool | Unset): Shorten the halo near line endpoints (keeps corners). Default: True.
    """

    width: float | Unset = 0.0
    shorten: bool | Unset = True

    def to_dict(self) -> dict[str, Any]:
        width = self.width

        shorten = self.shorten

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if width is not UNSET:
            field_dict["width"] = width
        if shorten is not UNSET:
            field_dict["shorten"] = shorten

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        width = d.pop("width", UNSET)

        shorten = d.pop("shorten", UNSET)

        halo = cls(
            width=width,
            shorten=shorten,
        )

        return halo

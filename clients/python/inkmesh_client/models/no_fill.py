from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

T = TypeVar("T", bound="NoFill")


@_attrs_define
class NoFill:
    """Background only; the surface still writes depth so hidden lines are removed.

    Attributes:
        mode (Literal['none']): Selects the fill; each mode has its own fields. Default: 'none'.
    """

    mode: Literal["none"] = "none"

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mode": mode,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        mode = cast(Literal["none"], d.pop("mode"))
        if mode != "none":
            raise ValueError(f"mode must match const 'none', got '{mode}'")

        no_fill = cls(
            mode=mode,
        )

        return no_fill

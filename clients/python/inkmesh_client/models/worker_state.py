from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.worker_state_state import WorkerStateState, check_worker_state_state
from ..types import UNSET, Unset

T = TypeVar("T", bound="WorkerState")


@_attrs_define
class WorkerState:
    """
    Attributes:
        index (int):
        state (WorkerStateState):
        restarts (int):
        renderer (None | str | Unset): GL renderer string of its context.
        detail (None | str | Unset): Why the last start failed, if it did.
    """

    index: int
    state: WorkerStateState
    restarts: int
    renderer: None | str | Unset = UNSET
    detail: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        index = self.index

        state: str = self.state

        restarts = self.restarts

        renderer: None | str | Unset
        if isinstance(self.renderer, Unset):
            renderer = UNSET
        else:
            renderer = self.renderer

        detail: None | str | Unset
        if isinstance(self.detail, Unset):
            detail = UNSET
        else:
            detail = self.detail

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "index": index,
                "state": state,
                "restarts": restarts,
            }
        )
        if renderer is not UNSET:
            field_dict["renderer"] = renderer
        if detail is not UNSET:
            field_dict["detail"] = detail

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        index = d.pop("index")

        state = check_worker_state_state(d.pop("state"))

        restarts = d.pop("restarts")

        def _parse_renderer(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        renderer = _parse_renderer(d.pop("renderer", UNSET))

        def _parse_detail(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        detail = _parse_detail(d.pop("detail", UNSET))

        worker_state = cls(
            index=index,
            state=state,
            restarts=restarts,
            renderer=renderer,
            detail=detail,
        )

        return worker_state

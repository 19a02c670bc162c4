from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.readiness_status import ReadinessStatus, check_readiness_status

if TYPE_CHECKING:
    from ..models.worker_state import WorkerState


T = TypeVar("T", bound="Readiness")


@_attrs_define
class Readiness:
    """
    Attributes:
        status (ReadinessStatus):
        renderer (None | str): GL renderer string (the first warm worker's).
        workers (list[WorkerState]):
    """

    status: ReadinessStatus
    renderer: None | str
    workers: list[WorkerState]

    def to_dict(self) -> dict[str, Any]:
        status: str = self.status

        renderer: None | str
        renderer = self.renderer

        workers = []
        for workers_item_data in self.workers:
            workers_item = workers_item_data.to_dict()
            workers.append(workers_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "status": status,
                "renderer": renderer,
                "workers": workers,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.worker_state import WorkerState

        d = dict(src_dict)
        status = check_readiness_status(d.pop("status"))

        def _parse_renderer(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        renderer = _parse_renderer(d.pop("renderer"))

        workers = []
        _workers = d.pop("workers")
        for workers_item_data in _workers:
            workers_item = WorkerState.from_dict(workers_item_data)

            workers.append(workers_item)

        readiness = cls(
            status=status,
            renderer=renderer,
            workers=workers,
        )

        return readiness

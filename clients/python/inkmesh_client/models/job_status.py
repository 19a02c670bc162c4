from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.job_status_state import JobStatusState, check_job_status_state
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.job_progress import JobProgress
    from ..models.job_status_error_type_0 import JobStatusErrorType0


T = TypeVar("T", bound="JobStatus")


@_attrs_define
class JobStatus:
    """
    Attributes:
        id (str): The job's id (the last segment of its Location).
        state (JobStatusState): `queued` → `running` → `done` | `failed`; `cancelled` after DELETE.
        progress (JobProgress):
        expires_in_s (int): Seconds until the job and its result are dropped.
        result (None | str | Unset): `done`: the URL of the rendered bytes (GET it).
        media_type (None | str | Unset): `done`: the result's content type.
        error (JobStatusErrorType0 | None | Unset): `failed`: the problem+json the synchronous request would have
            answered (its `status` included).
    """

    id: str
    state: JobStatusState
    progress: JobProgress
    expires_in_s: int
    result: None | str | Unset = UNSET
    media_type: None | str | Unset = UNSET
    error: JobStatusErrorType0 | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.job_status_error_type_0 import JobStatusErrorType0

        id = self.id

        state: str = self.state

        progress = self.progress.to_dict()

        expires_in_s = self.expires_in_s

        result: None | str | Unset
        if isinstance(self.result, Unset):
            result = UNSET
        else:
            result = self.result

        media_type: None | str | Unset
        if isinstance(self.media_type, Unset):
            media_type = UNSET
        else:
            media_type = self.media_type

        error: dict[str, Any] | None | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        elif isinstance(self.error, JobStatusErrorType0):
            error = self.error.to_dict()
        else:
            error = self.error

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "id": id,
                "state": state,
                "progress": progress,
                "expires_in_s": expires_in_s,
            }
        )
        if result is not UNSET:
            field_dict["result"] = result
        if media_type is not UNSET:
            field_dict["media_type"] = media_type
        if error is not UNSET:
            field_dict["error"] = error

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.job_progress import JobProgress
        from ..models.job_status_error_type_0 import JobStatusErrorType0

        d = dict(src_dict)
        id = d.pop("id")

        state = check_job_status_state(d.pop("state"))

        progress = JobProgress.from_dict(d.pop("progress"))

        expires_in_s = d.pop("expires_in_s")

        def _parse_result(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        result = _parse_result(d.pop("result", UNSET))

        def _parse_media_type(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        media_type = _parse_media_type(d.pop("media_type", UNSET))

        def _parse_error(data: object) -> JobStatusErrorType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                error_type_0 = JobStatusErrorType0.from_dict(data)

                return error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JobStatusErrorType0 | None | Unset, data)

        error = _parse_error(d.pop("error", UNSET))

        job_status = cls(
            id=id,
            state=state,
            progress=progress,
            expires_in_s=expires_in_s,
            result=result,
            media_type=media_type,
            error=error,
        )

        return job_status

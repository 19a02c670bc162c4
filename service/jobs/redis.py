"""Jobs in the shared Redis of ``INKMESH_MESH_STORE=redis://...``, so any replica answers::

    inkmesh:job:<id>          the JobRecord JSON
    inkmesh:job:<id>:result   the result's bytes, once done

Both keys expire at the record's ``expires`` (Redis ``EXAT``), so Redis drops a job whole.
Redis unreachable is :class:`~service.errors.StoreUnavailable` (503, Retry-After).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager

import redis
from redis.backoff import NoBackoff
from redis.retry import Retry

from service.errors import StoreUnavailable
from service.jobs import JobRecord
from service.store.redis import CONNECT_TIMEOUT_S, SOCKET_TIMEOUT_S, redacted

KEY_PREFIX = "inkmesh:job:"


class RedisJobStore:
    def __init__(self, url: str, *, retry_after_s: int) -> None:
        self.url = redacted(url)
        self.retry_after_s = retry_after_s
        self._redis = redis.Redis.from_url(
            url, socket_connect_timeout=CONNECT_TIMEOUT_S, socket_timeout=SOCKET_TIMEOUT_S,
            retry=Retry(NoBackoff(), 1), retry_on_error=[redis.ConnectionError, redis.TimeoutError],
            client_name="inkmesh-jobs",
        )

    @contextmanager
    def _errors(self) -> Iterator[None]:
        try:
            yield
        except redis.RedisError as exc:
            raise StoreUnavailable(f"the job store (Redis at {self.url}) failed: {exc}; retry later",
                                   retry_after_s=self.retry_after_s) from exc

    def put(self, record: JobRecord) -> None:
        with self._errors():
            self._redis.set(KEY_PREFIX + record.id, record.to_json(), exat=math.ceil(record.expires))

    def get(self, job_id: str) -> JobRecord | None:
        with self._errors():
            raw = self._redis.get(KEY_PREFIX + job_id)
        return None if raw is None else JobRecord.from_json(raw)

    def put_result(self, record: JobRecord, body: bytes) -> None:
        with self._errors():
            pipe = self._redis.pipeline(transaction=True)
            pipe.set(KEY_PREFIX + record.id + ":result", body, exat=math.ceil(record.expires))
            pipe.set(KEY_PREFIX + record.id, record.to_json(), exat=math.ceil(record.expires))
            pipe.execute()

    def result(self, job_id: str) -> bytes | None:
        with self._errors():
            raw = self._redis.get(KEY_PREFIX + job_id + ":result")
        return None if raw is None else bytes(raw)  # type: ignore[arg-type]

    def close(self) -> None:
        self._redis.close()

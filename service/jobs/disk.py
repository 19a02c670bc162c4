"""Jobs in a local directory (the embedded default, beside the disk mesh store)::

    <id>.job      the JobRecord JSON (written last: its state says whether <id>.out is whole)
    <id>.out      the result's bytes, once done

Files are written to a temporary name and renamed into place. Expired jobs are deleted
when read and swept on every new job.
"""

from __future__ import annotations

import time
from pathlib import Path

from service.files import write_atomic
from service.jobs import JobRecord


class DiskJobStore:
    def __init__(self, directory: Path) -> None:
        self.directory = directory
        directory.mkdir(parents=True, exist_ok=True)

    def put(self, record: JobRecord) -> None:
        if not self._path(record.id, ".job").exists():  # a new job: sweep the expired ones
            self._sweep()
        write_atomic(self._path(record.id, ".job"), record.to_json().encode())

    def get(self, job_id: str) -> JobRecord | None:
        try:
            record = JobRecord.from_json(self._path(job_id, ".job").read_bytes())
        except (FileNotFoundError, ValueError):
            return None
        if record.expires <= time.time():
            self._remove(job_id)
            return None
        return record

    def put_result(self, record: JobRecord, body: bytes) -> None:
        write_atomic(self._path(record.id, ".out"), body)
        write_atomic(self._path(record.id, ".job"), record.to_json().encode())

    def result(self, job_id: str) -> bytes | None:
        try:
            return self._path(job_id, ".out").read_bytes()
        except FileNotFoundError:
            return None

    def close(self) -> None:
        pass

    def _path(self, job_id: str, suffix: str) -> Path:
        return self.directory / f"{job_id}{suffix}"

    def _remove(self, job_id: str) -> None:
        for suffix in (".out", ".job"):
            self._path(job_id, suffix).unlink(missing_ok=True)

    def _sweep(self) -> None:
        now = time.time()
        for path in self.directory.glob("*.job"):
            try:
                if JobRecord.from_json(path.read_bytes()).expires <= now:
                    self._remove(path.stem)
            except (OSError, ValueError, TypeError):
                continue

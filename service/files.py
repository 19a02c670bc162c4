"""Files written whole or not at all (the disk mesh and job stores)."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

Chunk = bytes | bytearray | memoryview


def write_atomic(path: Path, data: Chunk | Iterable[Chunk]) -> None:
    """``data`` (bytes, or chunks written in order) to ``path`` through a temporary file in
    the same folder and a rename: a reader sees the old file or the new one, never half of it."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            if isinstance(data, (bytes, bytearray, memoryview)):
                f.write(data)
            else:
                f.writelines(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def temporary_path(folder: Path, name: str) -> Path:
    """A new empty file in ``folder`` (created, so the name is this caller's) whose name ends
    in ``.tmp``: what a store's start-up scan removes as debris if a crash leaves it."""
    fd, tmp = tempfile.mkstemp(dir=folder, prefix="." + name + ".", suffix=".tmp")
    os.close(fd)
    return Path(tmp)

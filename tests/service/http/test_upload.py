"""The mesh part streams: hashed as content_hash would, copied exactly, refused past the
limit with nothing left behind."""

from __future__ import annotations

import asyncio
import hashlib
import io
from pathlib import Path

import pytest
from starlette.datastructures import UploadFile

from renderer.errors import LimitExceeded, MeshError
from service.http import upload as upload_module
from service.http.upload import read_upload, stage_upload
from service.settings import Settings


def part(data: bytes, name: str = "mesh.obj") -> UploadFile:
    return UploadFile(io.BytesIO(data), filename=name)


def settings(tmp_path: Path, limit: int) -> Settings:
    return Settings(store_dir=tmp_path, max_upload_bytes=limit, workers=1)


def test_a_staged_upload_is_the_bytes_under_their_content_hash(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(upload_module, "CHUNK", 7)  # many pieces
    data = bytes(range(256)) * 3
    staged = tmp_path / "staged.tmp"
    staged.touch()
    got = asyncio.run(stage_upload(part(data), None, settings(tmp_path, 10_000), staged))
    assert got.mesh_id == hashlib.sha256(b"obj\0" + data).hexdigest()
    assert (got.fmt, got.size, got.path, got.model) == ("obj", len(data), staged, None)
    assert staged.read_bytes() == data


def test_a_zip_uploads_model_choice_is_part_of_its_id(tmp_path: Path) -> None:
    staged = tmp_path / "staged.tmp"
    got = asyncio.run(stage_upload(part(b"PK..", "m.zip"), None, settings(tmp_path, 100), staged, "a/b.obj"))
    assert got.mesh_id == hashlib.sha256(b"zip:a/b.obj\0PK..").hexdigest()


def test_an_upload_past_the_limit_is_413_and_its_staged_file_is_gone(tmp_path: Path,
                                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(upload_module, "CHUNK", 100)
    staged = tmp_path / "staged.tmp"
    staged.touch()
    with pytest.raises(LimitExceeded, match=r"mesh upload is over 1,000 bytes, the limit \(INKMESH_MAX_UPLOAD_BYTES\)"):
        asyncio.run(stage_upload(part(b"v 0 0 0\n" * 200), None, settings(tmp_path, 1_000), staged))
    assert not staged.exists()


def test_an_empty_upload_is_a_mesh_error_and_its_staged_file_is_gone(tmp_path: Path) -> None:
    staged = tmp_path / "staged.tmp"
    staged.touch()
    with pytest.raises(MeshError, match="mesh file is empty"):
        asyncio.run(stage_upload(part(b""), None, settings(tmp_path, 1_000), staged))
    assert not staged.exists()


def test_read_upload_gives_the_same_id_and_bytes_and_the_same_limit(tmp_path: Path) -> None:
    data = b"v 0 0 0\n" * 20
    got = asyncio.run(read_upload(part(data), None, settings(tmp_path, 1_000)))
    assert (got.mesh_id, got.data) == (hashlib.sha256(b"obj\0" + data).hexdigest(), data)
    with pytest.raises(LimitExceeded, match="mesh upload is over 100 bytes"):
        asyncio.run(read_upload(part(data), None, settings(tmp_path, 100)))

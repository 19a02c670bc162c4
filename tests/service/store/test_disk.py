"""DiskMeshStore: bounded by bytes, LRU eviction, atomic writes, survives a restart."""

from __future__ import annotations

import threading
from pathlib import Path

import pytest
from mesh_entries import info

from renderer.errors import LimitExceeded
from service.errors import NotFound
from service.store.disk import DiskMeshStore


def test_put_then_get_and_read_return_what_was_stored(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=10_000)
    store.put(info(1, 5), b"hello")
    assert store.get(info(1, 5).id) == info(1, 5)
    assert store.read(info(1, 5).id) == b"hello"
    assert store.total_bytes > 5


def test_unknown_id_is_none_and_read_raises_not_found(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=10_000)
    assert store.get(info(9, 1).id) is None
    with pytest.raises(NotFound, match="POST /v1/meshes"):
        store.read(info(9, 1).id)


def test_least_recently_used_entry_is_evicted_past_the_cap(tmp_path: Path) -> None:
    entry = 500 + len(info(0, 500).model_dump_json())
    store = DiskMeshStore(tmp_path, max_bytes=3 * entry + 10)  # three fit, four do not
    for n in range(3):
        store.put(info(n, 500), b"x" * 500)
    store.get(info(0, 500).id)  # 0 is now more recent than 1
    store.put(info(3, 500), b"x" * 500)
    assert store.get(info(1, 500).id) is None
    assert store.get(info(0, 500).id) is not None
    assert store.total_bytes <= 3 * entry + 10
    assert not (tmp_path / f"{info(1, 500).id}.mesh").exists()


def test_a_mesh_larger_than_the_store_is_refused(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=100)
    with pytest.raises(LimitExceeded, match="at most 100 bytes"):
        store.put(info(1, 500), b"x" * 500)


def test_delete_removes_files_and_counts(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=10_000)
    store.put(info(1, 5), b"hello")
    assert store.delete(info(1, 5).id)
    assert not store.delete(info(1, 5).id)
    assert store.total_bytes == 0
    assert list(tmp_path.iterdir()) == []


def test_concurrent_puts_of_one_mesh_leave_one_whole_entry_and_no_temp_files(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=10**8)
    data = bytes(range(256)) * 4000
    threads = [threading.Thread(target=store.put, args=(info(7, len(data)), data)) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert store.read(info(7, 1).id) == data
    assert sorted(p.suffix for p in tmp_path.iterdir()) == [".json", ".mesh"]


def test_a_new_store_on_the_same_directory_finds_the_entries(tmp_path: Path) -> None:
    DiskMeshStore(tmp_path, max_bytes=10_000).put(info(1, 5), b"hello")
    (tmp_path / ".stale.tmp").write_bytes(b"debris")
    again = DiskMeshStore(tmp_path, max_bytes=10_000)
    assert again.read(info(1, 5).id) == b"hello"
    assert not (tmp_path / ".stale.tmp").exists()

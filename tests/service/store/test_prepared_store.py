"""Prepared entries in both stores: inside the mesh's entry, so counted, evicted, expired and
deleted with it; written only where they belong; staged uploads moved into place."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
import redis
from mesh_entries import info
from test_redis import RedisServer

from renderer.errors import LimitExceeded
from service.store import MeshStore
from service.store.disk import DiskMeshStore, DiskPrepared
from service.store.redis import KEY_PREFIX, RedisMeshStore

PREP = bytes(range(256)) * 40  # 10,240 bytes standing in for an encoded entry


@pytest.fixture(scope="module")
def redis_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[RedisServer]:
    server = RedisServer(tmp_path_factory.mktemp("redis-prepared"))
    server.start()
    yield server
    server.stop()


@pytest.fixture(params=["disk", "redis"])
def store(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[MeshStore]:
    if request.param == "disk":
        yield DiskMeshStore(tmp_path / "store", max_bytes=10**6)
        return
    server: RedisServer = request.getfixturevalue("redis_server")
    with redis.Redis(port=server.port) as r:
        r.flushall()
    made = RedisMeshStore(server.url, ttl_s=3600, retry_after_s=1, staging_dir=tmp_path / "staging")
    yield made
    made.close()


def stored(store: MeshStore, n: int, data: bytes = b"mesh bytes", space: str | None = None) -> str:
    """Upload order: the worker's prepared entry first, then the staged file moved in."""
    entry = info(n, len(data))
    assert store.write_prepared(entry.id, [memoryview(PREP)], space=space, must_exist=False)
    staged = store.stage(space=space)
    staged.write_bytes(data)
    store.put_file(entry, staged, space=space)
    assert not staged.exists()
    return entry.id


def test_an_uploaded_entry_reads_back_its_mesh_and_its_prepared_entry(store: MeshStore) -> None:
    mesh_id = stored(store, 1)
    assert store.read(mesh_id) == b"mesh bytes"
    assert bytes(store.read_prepared(mesh_id) or b"") == PREP


def test_a_lazy_write_needs_the_entry_and_leaves_nothing_without_it(store: MeshStore) -> None:
    absent = info(2, 1).id
    assert not store.write_prepared(absent, [memoryview(PREP)], space=None, must_exist=True)
    assert store.read_prepared(absent) is None and store.get(absent) is None
    if isinstance(store, DiskMeshStore):
        assert not any(store.directory.rglob("*.prep"))
    else:
        assert not store._redis.exists(KEY_PREFIX + absent)


def test_a_lazy_write_replaces_the_prepared_entry(store: MeshStore) -> None:
    mesh_id = stored(store, 3)
    assert store.write_prepared(mesh_id, [memoryview(b"new"), memoryview(b"er")], must_exist=True)
    assert bytes(store.read_prepared(mesh_id) or b"") == b"newer"


def test_deleting_the_mesh_deletes_its_prepared_entry(store: MeshStore) -> None:
    mesh_id = stored(store, 4)
    assert store.delete(mesh_id)
    assert store.read_prepared(mesh_id) is None


def test_spaces_keep_their_own_prepared_entries(store: MeshStore) -> None:
    mesh_id = stored(store, 5, space="alice")
    assert store.read_prepared(mesh_id, space="alice") is not None
    assert store.read_prepared(mesh_id) is None and store.read_prepared(mesh_id, space="bob") is None


def test_the_disk_store_counts_the_prepared_entry_and_evicts_it_with_its_mesh(tmp_path: Path) -> None:
    size = 10 + len(info(0, 10).model_dump_json())
    store = DiskMeshStore(tmp_path, max_bytes=2 * (size + len(PREP)) + 100)  # two entries with PREP fit
    ids = [stored(store, n) for n in range(2)]
    assert store.total_bytes == 2 * (size + len(PREP))
    stored(store, 2)
    assert store.get(ids[0]) is None and not (tmp_path / f"{ids[0]}.prep").exists()
    assert store.read_prepared(ids[1]) is not None


def test_the_disk_store_counts_a_prepared_entry_a_worker_wrote_later(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=10**6)
    entry = info(7, 10)
    store.put(entry, b"x" * 10)
    before = store.total_bytes
    assert DiskPrepared(tmp_path).write_prepared(entry.id, [memoryview(PREP)], must_exist=True)
    assert store.get(entry.id) == entry  # a use: it sees the new file
    assert store.total_bytes == before + len(PREP)
    assert DiskMeshStore(tmp_path, max_bytes=10**6).total_bytes == before + len(PREP)  # and after a restart


def test_a_prepared_entry_past_the_cap_is_dropped_and_the_mesh_kept(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=len(PREP) // 2)
    mesh_id = stored(store, 8)
    assert store.get(mesh_id) is not None and store.read(mesh_id) == b"mesh bytes"
    assert store.read_prepared(mesh_id) is None and store.total_bytes < len(PREP)


def test_a_mesh_over_the_cap_is_413_and_leaves_no_file(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=100)
    entry = info(9, 200)
    store.write_prepared(entry.id, [memoryview(PREP)], must_exist=False)
    staged = store.stage()
    staged.write_bytes(b"y" * 200)
    with pytest.raises(LimitExceeded, match="mesh store holds at most 100 bytes"):
        store.put_file(entry, staged)
    staged.unlink(missing_ok=True)  # what the route's finally does
    assert sorted(os.listdir(tmp_path)) == []


def test_a_restart_drops_prepared_entries_whose_mesh_is_gone(tmp_path: Path) -> None:
    store = DiskMeshStore(tmp_path, max_bytes=10**6)
    DiskPrepared(tmp_path).write_prepared(info(10, 1).id, [memoryview(PREP)], must_exist=False)
    leftover = store.stage()  # an upload cut off by a crash
    DiskMeshStore(tmp_path, max_bytes=10**6)
    assert sorted(os.listdir(tmp_path)) == [] and not leftover.exists()


def test_redis_keeps_big_prepared_entries_in_pieces_and_rewrites_them_whole(
        store: MeshStore, monkeypatch: pytest.MonkeyPatch) -> None:
    if not isinstance(store, RedisMeshStore):
        pytest.skip("the Redis layout")
    monkeypatch.setattr("service.store.redis.PREP_PIECE", 1000)
    mesh_id = stored(store, 11)
    fields = {k.decode() for k in store._redis.hkeys(KEY_PREFIX + mesh_id)}
    assert {f"prep:{i}" for i in range(11)} <= fields and "prep:11" not in fields
    assert bytes(store.read_prepared(mesh_id) or b"") == PREP
    assert store.write_prepared(mesh_id, [memoryview(b"z" * 1500)], must_exist=True)
    fields = {k.decode() for k in store._redis.hkeys(KEY_PREFIX + mesh_id)}
    assert fields == {"info", "data", "prep", "prep_bytes", "prep:0", "prep:1"}
    assert store.read_prepared(mesh_id) == b"z" * 1500


def test_redis_gives_an_uploads_prepared_entry_the_entrys_ttl(store: MeshStore) -> None:
    if not isinstance(store, RedisMeshStore):
        pytest.skip("the Redis layout")
    mesh_id = info(12, 1).id
    store.write_prepared(mesh_id, [memoryview(PREP)], must_exist=False)  # an upload whose put never came
    assert 0 < store._redis.ttl(KEY_PREFIX + mesh_id) <= 3600
    assert store.get(mesh_id) is None  # no info: not an entry


def test_redis_counts_the_prepared_entry_in_a_spaces_cap(redis_server: RedisServer, tmp_path: Path) -> None:
    with redis.Redis(port=redis_server.port) as r:
        r.flushall()
    entry = 10 + len(info(0, 10).model_dump_json())
    store = RedisMeshStore(redis_server.url, ttl_s=3600, retry_after_s=1, staging_dir=tmp_path,
                           max_space_bytes=2 * (entry + len(PREP)) + 100)
    ids = [stored(store, n, space="alice") for n in range(3)]  # the third pushes the first out
    assert store.get(ids[0], space="alice") is None
    assert all(store.read_prepared(i, space="alice") is not None for i in ids[1:])
    store.close()

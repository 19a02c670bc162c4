"""A worker that does not hold a stored mesh renders it from the store's prepared entry, the
same bytes as a worker that parsed it; an entry it cannot verify is logged, ignored and
written again; a store that lost the entry (or the mesh) still renders."""

from __future__ import annotations

import logging
import struct
from collections.abc import Iterator
from pathlib import Path

import pytest

from api_schemas.request import RenderRequest
from renderer import prepared_io
from renderer.mesh import content_hash
from service.errors import NotFound
from service.pool.protocol import Failed, Job, Rendered, Stats, WorkerConfig
from service.pool.slots import error_of
from service.pool.worker import Worker, mesh_stats
from service.store.disk import DiskMeshStore
from service.store.prepared import SharedPrepared

REQUEST = RenderRequest.model_validate({"preset": "toon", "output": {"width": 96, "height": 72}})


def config(index: int, store_dir: Path | None) -> WorkerConfig:
    shared = SharedPrepared("disk", store_dir, 0, None) if store_dir is not None else None
    return WorkerConfig(index=index, cache_size=4, max_faces=200_000, stencil_max_faces=50_000, max_bytes=2**26,
                        memory_mb=0, egl_device=None, llvmpipe_threads=None, png_level=1, fault_injection=False,
                        shared=shared)


@pytest.fixture(scope="module")
def store_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("prepared-store")


@pytest.fixture(scope="module")
def workers(store_dir: Path) -> Iterator[tuple[Worker, Worker]]:
    """The worker that parsed the upload, and one that never holds a mesh before a job."""
    made = Worker(config(0, store_dir)), Worker(config(1, store_dir))
    yield made
    for worker in made:
        worker.close()


@pytest.fixture
def bunny(meshes_dir: Path, store_dir: Path, workers: tuple[Worker, Worker]) -> tuple[str, bytes, bytes]:
    """The bunny uploaded as the route does (stats job on a staged file, then put_file):
    its id, its bytes, and the PNG of the worker that parsed it."""
    data = (meshes_dir / "stanford-bunny.obj").read_bytes()
    mesh_id = content_hash(data, "obj")
    store = DiskMeshStore(store_dir, max_bytes=2**30)
    if store.get(mesh_id) is None:
        staged = store.stage()
        staged.write_bytes(data)
        uploader = workers[0]
        reply = uploader.handle(Job("stats", mesh_id, "obj", None, None, stored=True, path=str(staged)))
        assert isinstance(reply, Stats) and reply.parsed
        assert (store_dir / f"{mesh_id}.prep").exists(), "written before the upload's reply"
        from api_schemas.meshes import MeshInfo

        info = MeshInfo(id=mesh_id, format="obj", bytes=len(data), **mesh_stats(uploader.renderer.cached(mesh_id)).model_dump())  # type: ignore[arg-type]
        store.put_file(info, staged)
    parsed = workers[0].handle(Job("render", mesh_id, "obj", data, REQUEST))
    assert isinstance(parsed, Rendered)
    return mesh_id, data, parsed.body


def render_fresh(worker: Worker, mesh_id: str, data: bytes | None) -> Rendered:
    worker.renderer.forget(mesh_id)
    reply = worker.handle(Job("render", mesh_id, "obj", data, REQUEST, stored=True))
    assert isinstance(reply, Rendered), reply
    worker.after_reply()
    return reply


def test_a_fresh_worker_renders_from_the_prepared_entry_without_the_bytes(
        workers: tuple[Worker, Worker], bunny: tuple[str, bytes, bytes]) -> None:
    mesh_id, _, parsed_png = bunny
    reply = render_fresh(workers[1], mesh_id, None)  # no bytes: only the store can have supplied it
    assert reply.body == parsed_png
    assert workers[1].renderer.cached(mesh_id) is not None


def damage(path: Path, how: str) -> None:
    blob = bytearray(path.read_bytes())
    if how == "corrupt":
        blob[len(blob) // 2] ^= 0xFF
    else:
        blob[8:12] = struct.pack("<I", prepared_io.FORMAT_VERSION + 1)
    path.write_bytes(bytes(blob))


@pytest.mark.parametrize("how", ["corrupt", "stale"])
def test_an_entry_that_does_not_verify_is_logged_ignored_and_written_again(
        workers: tuple[Worker, Worker], bunny: tuple[str, bytes, bytes], store_dir: Path,
        caplog: pytest.LogCaptureFixture, how: str) -> None:
    mesh_id, data, parsed_png = bunny
    prep = store_dir / f"{mesh_id}.prep"
    damage(prep, how)
    with caplog.at_level(logging.INFO, logger="inkmesh.store"):
        reply = render_fresh(workers[1], mesh_id, data)
    assert reply.body == parsed_png
    assert f"{how} entry ignored" in caplog.text
    assert prepared_io.decode(prep.read_bytes(), key=mesh_id).mesh.content_hash == mesh_id  # rewritten
    damage(prep, how)  # a render by id carries no bytes: the worker reads the stored file instead
    assert render_fresh(workers[1], mesh_id, None).body == parsed_png
    assert prepared_io.decode(prep.read_bytes(), key=mesh_id).mesh.content_hash == mesh_id


def test_a_prepared_entry_the_store_dropped_is_recomputed_and_written_again(
        workers: tuple[Worker, Worker], bunny: tuple[str, bytes, bytes], store_dir: Path) -> None:
    mesh_id, data, parsed_png = bunny
    prep = store_dir / f"{mesh_id}.prep"
    prep.unlink()
    assert render_fresh(workers[1], mesh_id, data).body == parsed_png
    assert prep.exists()


def test_a_mesh_evicted_from_the_store_still_renders_and_is_not_brought_back(
        workers: tuple[Worker, Worker], meshes_dir: Path, store_dir: Path) -> None:
    data = (meshes_dir / "teapot.obj").read_bytes()
    mesh_id = content_hash(data, "obj")  # a render by id whose entry went between route and worker
    reply = render_fresh(workers[1], mesh_id, data)
    assert reply.body[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (store_dir / f"{mesh_id}.prep").exists()


def test_a_mesh_gone_from_the_store_before_the_worker_read_it_is_not_found(workers: tuple[Worker, Worker]) -> None:
    reply = workers[1].handle(Job("render", "ab" * 32, "obj", None, REQUEST, stored=True))
    assert isinstance(reply, Failed) and reply.error == "NotFound"
    assert "left the store (evicted or deleted) before a worker could read it; upload it again" in reply.message
    assert isinstance(error_of(reply), NotFound)  # the pool answers it as a 404


def test_meshes_outside_the_store_and_workers_without_sharing_write_nothing(
        workers: tuple[Worker, Worker], meshes_dir: Path, store_dir: Path, tmp_path: Path) -> None:
    data = (meshes_dir / "fandisk.obj").read_bytes()
    mesh_id = content_hash(data, "obj")
    reply = workers[1].handle(Job("stats", mesh_id, "obj", data, None))  # not stored: POST /v1/render's kind
    assert isinstance(reply, Stats)
    assert not (store_dir / f"{mesh_id}.prep").exists()
    plain = Worker(config(2, None))
    try:
        staged = tmp_path / "upload.tmp"
        staged.write_bytes(data)
        assert isinstance(plain.handle(Job("stats", mesh_id, "obj", None, None, stored=True, path=str(staged))), Stats)
    finally:
        plain.close()
    assert not (store_dir / f"{mesh_id}.prep").exists()

"""Rendered bytes from worker to client through the reply buffer, on a live server: the
same bytes as an in-process render, large ones too; a worker that dies with its body in
the buffer costs that request only and leaves no shared memory behind."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from liveserver import LiveServer, assert_problem, assert_still_serves

from api_schemas.request import RenderRequest
from renderer import Renderer
from service.pool import reply_buffer

pytestmark = pytest.mark.skipif(not hasattr(os, "memfd_create"), reason="no memfd_create on this OS")


@pytest.fixture(scope="module")
def local() -> Iterator[Renderer]:
    renderer = Renderer()
    yield renderer
    renderer.close()


def memfds() -> set[int]:
    """Inodes of the reply buffers open in this process (the live servers' pools run here:
    this module's and any other the session keeps)."""
    found = set()
    for fd in os.listdir("/proc/self/fd"):
        try:
            if reply_buffer.NAME in os.readlink(f"/proc/self/fd/{fd}"):
                found.add(os.stat(f"/proc/self/fd/{fd}").st_ino)
        except FileNotFoundError:
            pass
    return found


@pytest.mark.parametrize("params", [
    {"preset": "technical", "output": {"width": 2048, "height": 2048}},
    {"preset": "toon", "output": {"width": 320, "height": 200, "antialias": 1}},
    {"preset": "hidden_line", "output": {"width": 1024, "height": 1024, "format": "svg"}},
], ids=["png-2048", "png-small", "svg-1024"])
def test_the_client_gets_the_bytes_an_in_process_render_encodes(
        server: LiveServer, local: Renderer, meshes_dir: Path, params: dict[str, object]) -> None:
    data = (meshes_dir / "fandisk.obj").read_bytes()
    prepared = local.load(data, "fandisk.obj")
    expected, media_type = local.render(prepared, RenderRequest.model_validate(params)).encode(level=1)
    with server.client() as client:
        mesh_id = client.post("/v1/meshes", files={"mesh": ("fandisk.obj", data)}).json()["id"]
        for _ in range(2):  # both workers, whichever holds the mesh
            r = client.post(f"/v1/meshes/{mesh_id}/render", json=params)
            assert r.status_code == 200, r.text
            assert r.headers["content-type"] == media_type
            assert r.headers["content-length"] == str(len(expected))
            assert r.content == expected
    assert server.metric("inkmesh_queue_depth") == 0


def test_a_worker_dying_with_its_body_in_the_buffer_leaks_nothing(server: LiveServer, meshes_dir: Path) -> None:
    """The ``reply_crash`` fault: the body is written, the worker crashes before its message;
    the job is retried, crashes the next worker too (500), and both are replaced with fresh
    buffers: the old ones closed, as many open as before, nothing in /dev/shm, and the next
    render is whole."""
    server.wait_ready()
    before = memfds()
    assert len(before) >= server.settings.workers
    shm_before = set(os.listdir("/dev/shm")) if os.path.isdir("/dev/shm") else set()
    restarts = server.metric("inkmesh_worker_restarts_total", reason="crash")
    params = {"output": {"width": 96, "height": 80}}
    with server.client() as client:
        r = client.post("/v1/render", files={"mesh": ("teapot.obj", (meshes_dir / "teapot.obj").read_bytes())},
                        data={"params": json.dumps(params)}, headers={"X-Inkmesh-Fault": "reply_crash"})
        assert_problem(r, 500, "crashed two workers", "SIGSEGV")
        server.wait_for("inkmesh_worker_restarts_total", restarts + 2, reason="crash")
        server.wait_ready()
        after = memfds()
        # the crashed workers' buffers are closed (the retry may have crashed the same slot's
        # respawned worker: then one old buffer is gone and the one between was closed too)
        assert len(after) == len(before) and before - after
        if os.path.isdir("/dev/shm"):
            assert set(os.listdir("/dev/shm")) <= shm_before
        assert_still_serves(client)
        again = client.post("/v1/render", files={"mesh": ("teapot.obj", (meshes_dir / "teapot.obj").read_bytes())},
                            data={"params": json.dumps({"output": {"width": 97, "height": 80}})})
        assert again.status_code == 200 and again.content.startswith(b"\x89PNG\r\n\x1a\n")

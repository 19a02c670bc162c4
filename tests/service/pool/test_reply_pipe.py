"""Replies the loop reads off the pipe itself (:mod:`service.pool.process`), on a live
server: a body sent through the pipe (as when the reply buffer refuses it) larger than the
socket's buffer, a large body read back from the buffer on a thread, and a worker that
dies with half of its message in the pipe."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest
from liveserver import LiveServer, assert_problem, assert_still_serves

from api_schemas.request import RenderRequest
from renderer import Renderer
from service.pool import process

BIG_PNG = {"preset": "technical", "output": {"width": 2048, "height": 2048}}  # ~300 KB
SOCKET_BUFFER = 212_992  # Linux's default net.core.wmem_max / rmem_max


@pytest.fixture(scope="module")
def local() -> Iterator[Renderer]:
    renderer = Renderer()
    yield renderer
    renderer.close()


def expected(local: Renderer, data: bytes, params: dict[str, object]) -> bytes:
    prepared = local.load(data, "fandisk.obj")
    body, _ = local.render(prepared, RenderRequest.model_validate(params)).encode(level=1)
    return body


def render_twice(server: LiveServer, data: bytes, params: dict[str, object],
                 headers: dict[str, str] | None = None) -> list[bytes]:
    with server.client() as client:
        mesh_id = client.post("/v1/meshes", files={"mesh": ("fandisk.obj", data)}).json()["id"]
        bodies = []
        for _ in range(2):  # both workers, whichever holds the mesh
            r = client.post(f"/v1/meshes/{mesh_id}/render", json=params, headers=headers or {})
            assert r.status_code == 200, r.text
            bodies.append(r.content)
        return bodies


def test_a_body_through_the_pipe_larger_than_the_socket_buffer_arrives_whole(
        server: LiveServer, local: Renderer, meshes_dir: Path) -> None:
    data = (meshes_dir / "fandisk.obj").read_bytes()
    want = expected(local, data, BIG_PNG)
    assert len(want) > 1.2 * SOCKET_BUFFER  # so the worker's send blocks until the loop has read part
    assert render_twice(server, data, BIG_PNG, {"X-Inkmesh-Fault": "reply_pipe"}) == [want, want]
    assert server.metric("inkmesh_queue_depth") == 0


def test_a_large_body_read_back_on_a_thread_arrives_whole(
        server: LiveServer, local: Renderer, meshes_dir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The live server's pool runs in this process: a lower bound sends this body the way
    one over a MiB goes, read back off the loop, then delivered in order."""
    monkeypatch.setattr(process, "THREAD_UNPACK_BYTES", 1024)
    data = (meshes_dir / "fandisk.obj").read_bytes()
    want = expected(local, data, BIG_PNG)
    assert render_twice(server, data, BIG_PNG) == [want, want]
    small = {"preset": "toon", "output": {"width": 64, "height": 48}}  # under the bound: on the loop
    assert render_twice(server, data, small) == [expected(local, data, small)] * 2


def test_a_worker_dying_mid_message_costs_its_request_only(server: LiveServer, meshes_dir: Path) -> None:
    """The ``reply_cut`` fault: half of the reply's frame is in the pipe when the worker
    crashes; the cut frame is dropped, the job retried, the second crash answered 500, and
    both workers replaced."""
    server.wait_ready()
    restarts = server.metric("inkmesh_worker_restarts_total", reason="crash")
    params = {"output": {"width": 96, "height": 81}}
    with server.client() as client:
        r = client.post("/v1/render", files={"mesh": ("teapot.obj", (meshes_dir / "teapot.obj").read_bytes())},
                        data={"params": json.dumps(params)}, headers={"X-Inkmesh-Fault": "reply_cut"})
        assert_problem(r, 500, "crashed two workers", "SIGSEGV")
        server.wait_for("inkmesh_worker_restarts_total", restarts + 2, reason="crash")
        server.wait_ready()
        assert_still_serves(client)

"""The worker pool through a live server: concurrency, backpressure, crashes, deadlines.

Crash and hang faults come from the test-only ``X-Inkmesh-Fault`` header, honoured
because these servers run with ``fault_injection=True``.
"""

from __future__ import annotations

import json
import os
import signal
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx
from liveserver import CUBE, SMALL, LiveServer, assert_problem, assert_still_serves


def render(live: LiveServer, *, fault: str | None = None, mesh: bytes = CUBE,
           params: object = SMALL) -> httpx.Response:
    headers = {"X-Inkmesh-Fault": fault} if fault else {}
    with live.client() as client:
        return client.post("/v1/render", files={"mesh": ("cube.obj", mesh)},
                           data={"params": json.dumps(params)}, headers=headers)


def test_twenty_parallel_requests_with_two_workers_all_succeed(server: LiveServer, meshes_dir: Path) -> None:
    with server.client() as client:
        spot = client.post("/v1/meshes", files={"mesh": ("spot.obj", (meshes_dir / "spot.obj").read_bytes())})
        spot_id = spot.json()["id"]

    def one(n: int) -> int:
        with server.client() as client:
            if n % 2:
                r = client.post(f"/v1/meshes/{spot_id}/render", json={"output": {"width": 128 + n, "height": 96}})
            else:
                r = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)},
                                data={"params": json.dumps({"output": {"width": 64 + n, "height": 64}})})
            return r.status_code

    with ThreadPoolExecutor(20) as executor:
        statuses = list(executor.map(one, range(20)))
    assert statuses == [200] * 20
    assert server.metric("inkmesh_queue_depth") == 0


def test_a_full_queue_answers_503_with_retry_after_at_once(tight_server: LiveServer) -> None:
    """One worker, queue of one: a slow render runs, one waits, the third is refused."""
    with ThreadPoolExecutor(2) as executor:
        running = executor.submit(render, tight_server, fault="sleep:1.5")
        tight_server.wait_for("inkmesh_workers_busy", 1)
        waiting = executor.submit(render, tight_server)
        tight_server.wait_for("inkmesh_queue_depth", 1)
        refused = render(tight_server)
        body = assert_problem(refused, 503, "busy", "retry")
        assert refused.headers["retry-after"] == "1" and body["retry_after_s"] == 1
        assert running.result().status_code == 200
        assert waiting.result().status_code == 200
    assert tight_server.metric("inkmesh_rejected_total", reason="queue_full") >= 1
    with tight_server.client() as client:
        assert_still_serves(client)


def test_a_crashing_worker_fails_only_its_own_request_and_is_replaced(server: LiveServer) -> None:
    """The crash fault crashes every worker that runs the job: retried once, then a 500."""
    restarts = server.metric("inkmesh_worker_restarts_total", reason="crash")
    with ThreadPoolExecutor(5) as executor:
        crash = executor.submit(render, server, fault="crash", params={"output": {"width": 61, "height": 47}})
        others = [executor.submit(render, server, params={"output": {"width": 64 + n, "height": 48}})
                  for n in range(4)]
        assert_problem(crash.result(), 500, "crashed two workers", "SIGSEGV", "replaced")
        assert [f.result().status_code for f in others] == [200] * 4
    server.wait_for("inkmesh_worker_restarts_total", restarts + 2, reason="crash")
    server.wait_ready()
    with server.client() as client:
        assert_still_serves(client)
        workers = client.get("/readyz").json()["workers"]
        assert sum(w["restarts"] for w in workers) >= 1


def test_a_render_past_the_deadline_is_504_and_the_worker_is_replaced(tight_server: LiveServer) -> None:
    restarts = tight_server.metric("inkmesh_worker_restarts_total", reason="timeout")
    r = render(tight_server, fault="hang")
    assert_problem(r, 504, "3 s deadline")
    tight_server.wait_for("inkmesh_worker_restarts_total", restarts + 1, reason="timeout")
    tight_server.wait_ready()
    with tight_server.client() as client:
        assert_still_serves(client)


def test_a_request_waiting_for_a_restarting_worker_is_served_once_it_is_warm(server: LiveServer) -> None:
    """The other worker and the respawned one keep serving: a crash loses no queued job."""
    with ThreadPoolExecutor(2) as executor:
        crash = executor.submit(render, server, fault="crash", params={"output": {"width": 62, "height": 47}})
        assert crash.result().status_code == 500
        follow = [executor.submit(render, server) for _ in range(4)]
        assert [f.result().status_code for f in follow] == [200] * 4


def test_a_worker_killed_from_outside_mid_render_costs_no_request(server: LiveServer) -> None:
    """SIGKILL (the OOM killer, a node drain) of the busy worker: the job is retried on the
    next free worker and the client gets its image."""
    server.wait_ready()
    retries = server.metric("inkmesh_job_retries_total")
    with ThreadPoolExecutor(1) as executor:
        slow = executor.submit(render, server, fault="sleep:1.5", params={"output": {"width": 63, "height": 47}})
        server.wait_for("inkmesh_workers_busy", 1)
        busy = [pid for state, pid in server.worker_pids().values() if state == "busy"]
        assert len(busy) == 1 and busy[0] is not None
        os.kill(busy[0], signal.SIGKILL)
        r = slow.result()
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "image/png"
    assert server.metric("inkmesh_job_retries_total") == retries + 1
    server.wait_ready()


def test_a_job_that_crashes_two_workers_is_quarantined(server: LiveServer) -> None:
    """Crash, retry, crash: a 500; asked again (with or without the fault) it is refused at
    once, and no further worker dies."""
    server.wait_ready()
    params = {"output": {"width": 59, "height": 41}}
    restarts = server.metric("inkmesh_worker_restarts_total", reason="crash")
    quarantined = server.metric("inkmesh_jobs_quarantined_total")
    assert_problem(render(server, fault="crash", params=params), 500, "crashed two workers",
                   "quarantined for 600 s (INKMESH_POISON_TTL_S)")
    assert server.metric("inkmesh_jobs_quarantined_total") == quarantined + 1
    for fault in ("crash", None):
        started = time.monotonic()
        again = render(server, fault=fault, params=params)
        assert time.monotonic() - started < 1.0
        assert_problem(again, 500, "quarantined", "INKMESH_POISON_TTL_S")
    server.wait_for("inkmesh_worker_restarts_total", restarts + 2, reason="crash")
    assert server.metric("inkmesh_rejected_total", reason="quarantined") >= 2
    server.wait_ready()
    time.sleep(0.5)
    assert server.metric("inkmesh_worker_restarts_total", reason="crash") == restarts + 2
    with server.client() as client:
        assert_still_serves(client)


def test_the_quarantine_ends_after_poison_ttl_s(tight_server: LiveServer) -> None:
    """INKMESH_POISON_TTL_S=3 here: refused at once within it, rendered again after it."""
    tight_server.wait_ready()
    params = {"output": {"width": 57, "height": 43}}
    assert_problem(render(tight_server, fault="crash", params=params), 500, "quarantined for 3 s")
    crashed = time.monotonic()
    assert_problem(render(tight_server, params=params), 500, "quarantined", "INKMESH_POISON_TTL_S")
    tight_server.wait_ready()
    time.sleep(max(0.0, 3.2 - (time.monotonic() - crashed)))
    r = render(tight_server, params=params)
    assert r.status_code == 200, r.text

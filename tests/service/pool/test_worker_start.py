"""A worker that cannot start: /readyz says why, requests get 503 in time, restarts back off."""

from __future__ import annotations

import json
import socket
import threading
import time
from pathlib import Path

import httpx
import uvicorn
from liveserver import CUBE, SMALL, LiveServer, assert_problem, base_settings, stop_server

from service.app import create_app


def test_a_worker_without_a_gl_context_reports_why_and_requests_are_refused(tmp_path: Path) -> None:
    settings = base_settings(tmp_path, workers=1, egl_device=99, render_timeout_s=1.5)
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    server = uvicorn.Server(uvicorn.Config(create_app(settings), log_level="critical", ws="none"))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    live = LiveServer(f"http://127.0.0.1:{sock.getsockname()[1]}", settings, server, thread)
    try:
        end = time.monotonic() + 60
        while True:
            try:
                r = httpx.get(live.url + "/readyz", timeout=5)
                if r.json()["workers"][0]["detail"]:
                    break
            except httpx.TransportError:
                pass
            assert time.monotonic() < end, "the failed start was never reported"
            time.sleep(0.05)
        assert r.status_code == 503 and r.json()["status"] == "starting"
        assert "device index 99" in r.json()["workers"][0]["detail"]
        with live.client() as client:
            refused = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)},
                                  data={"params": json.dumps(SMALL)})
        assert_problem(refused, 503, "no worker became free within 1.5 s")
        assert live.metric("inkmesh_worker_restarts_total", reason="start_failed") >= 1
    finally:
        stop_server(live)

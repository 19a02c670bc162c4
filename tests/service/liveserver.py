"""A live inkmesh server for tests: uvicorn on a free loopback port, in a thread of this
process, around ``create_app(Settings(...))``; clients are httpx. Plus the assertions every
route test shares. Fixtures are in ``conftest.py``."""

from __future__ import annotations

import re
import socket
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import httpx
import uvicorn
from meshgen import cube_obj
from readiness import wait_ready

from service.app import create_app
from service.settings import Settings

READY_TIMEOUT_S = 90.0


@dataclass
class LiveServer:
    url: str
    settings: Settings
    server: uvicorn.Server
    thread: threading.Thread

    def client(self, timeout: float = 60.0) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=timeout)

    def metric(self, name: str, **labels: str) -> float:
        """Sum of the samples of ``name`` whose labels include ``labels`` (0 if none)."""
        text = httpx.get(self.url + "/metrics", timeout=30).text
        total = 0.0
        for line in text.splitlines():
            match = re.match(r"^([a-zA-Z_:][\w:]*)(\{[^}]*\})?\s+(\S+)$", line)
            if not match or match.group(1) != name:
                continue
            found = dict(re.findall(r'(\w+)="([^"]*)"', match.group(2) or ""))
            if all(found.get(k) == v for k, v in labels.items()):
                total += float(match.group(3))
        return total

    def worker_pids(self) -> dict[int, tuple[str, int | None]]:
        """Worker index -> (state, pid), from the pool of the app this server runs."""
        app = self.server.config.app
        return app.state.pool.worker_pids()  # type: ignore[no-any-return,union-attr]

    def wait_ready(self, timeout: float = READY_TIMEOUT_S) -> None:
        wait_ready(self.url, timeout_s=timeout, poll_s=0.05)

    def wait_for(self, name: str, value: float, timeout: float = 30.0, **labels: str) -> None:
        end = time.monotonic() + timeout
        while self.metric(name, **labels) != value:
            if time.monotonic() > end:
                raise AssertionError(f"{name}{labels} never reached {value}")
            time.sleep(0.02)


def free_port() -> int:
    """A loopback port free now (for a server started by another process)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def start_server(settings: Settings) -> LiveServer:
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    config = uvicorn.Config(create_app(settings), log_level="warning", ws="none", lifespan="on",
                            timeout_graceful_shutdown=5)
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    live = LiveServer(f"http://127.0.0.1:{port}", settings, server, thread)
    live.wait_ready()
    return live


def stop_server(live: LiveServer) -> None:
    live.server.should_exit = True
    live.thread.join(60)


def base_settings(store: Path, **overrides: object) -> Settings:
    values: dict[str, object] = dict(
        workers=2, queue_depth=32, render_timeout_s=30.0, fault_injection=True,
        max_upload_bytes=4 * 2**20, max_faces=200_000, max_width=2048, max_height=2048,
        store_dir=store, store_max_bytes=64 * 2**20, worker_cache_size=8, cache_max_age_s=60,
        shutdown_grace_s=5.0, log_level="warning",
    )
    values.update(overrides)
    return Settings(**values)  # type: ignore[arg-type]


CUBE = cube_obj()
SMALL = {"output": {"width": 64, "height": 48}}


def assert_still_serves(client: httpx.Client) -> None:
    """The next good request after an error succeeds."""
    import json

    r = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(SMALL)})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "image/png"


def assert_problem(r: httpx.Response, status: int, *needles: str) -> dict[str, object]:
    """``r`` is problem+json with ``status`` whose detail names each of ``needles``."""
    assert r.status_code == status, r.text
    assert r.headers["content-type"].startswith("application/problem+json"), r.headers
    body: dict[str, object] = r.json()
    assert body["status"] == status
    assert str(body["type"]).startswith("urn:inkmesh:problem:")
    detail = str(body["detail"])
    for needle in needles:
        assert needle.lower() in detail.lower(), detail
    assert "Traceback" not in r.text and 'File "' not in r.text
    return body

"""Fixtures of the web front-end tests: the real service (uvicorn on a free loopback port,
two workers, the built front end, the shared meshes as samples) and the browser tools."""

from __future__ import annotations

import shutil
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
import uvicorn
from readiness import wait_ready
from webtools import CHROMIUM, WEB, WebServer, free_socket

from service.app import create_app
from service.settings import Settings


@pytest.fixture(scope="session")
def web_server(tmp_path_factory: pytest.TempPathFactory, meshes_dir: Path) -> Iterator[WebServer]:
    settings = Settings(
        workers=2, queue_depth=32, render_timeout_s=60.0, max_upload_bytes=16 * 2**20,
        max_width=2048, max_height=2048, store_dir=tmp_path_factory.mktemp("web-store"),
        web_dir=WEB / "dist", samples_dir=meshes_dir, log_level="warning", shutdown_grace_s=5.0,
    )
    sock = free_socket()
    url = f"http://127.0.0.1:{sock.getsockname()[1]}"
    server = uvicorn.Server(uvicorn.Config(create_app(settings), log_level="warning", ws="none",
                                           lifespan="on", timeout_graceful_shutdown=5))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    wait_ready(url, timeout_s=120, alive=lambda: None if thread.is_alive() else "its thread ended")
    yield WebServer(url, settings)
    server.should_exit = True
    thread.join(60)


@pytest.fixture(scope="session")
def node() -> str:
    """Node.js, with web/'s packages installed (scripts/setup_test.sh runs npm ci)."""
    path = shutil.which("node")
    if path is None:
        pytest.fail("node not found: run scripts/setup_test.sh (it installs Node.js and web/'s packages)")
    if not (WEB / "node_modules" / "playwright-core").is_dir():
        pytest.fail("web/node_modules is missing: run scripts/setup_test.sh (npm ci in web/)")
    return path


@pytest.fixture(scope="session")
def chromium() -> Path:
    """Debian's Chromium (never a downloaded browser)."""
    if not CHROMIUM.is_file():
        pytest.fail(f"{CHROMIUM} not found: run scripts/setup_test.sh (apt-get install chromium)")
    return CHROMIUM

"""Fixtures of the service tests: the live servers (see ``liveserver.py``)."""

from __future__ import annotations

from collections.abc import Iterator

import httpx
import pytest
from liveserver import LiveServer, base_settings, start_server, stop_server


@pytest.fixture(scope="session")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    """Two workers, a roomy queue, fault injection on: the server most tests share."""
    live = start_server(base_settings(tmp_path_factory.mktemp("store")))
    yield live
    stop_server(live)


@pytest.fixture(scope="session")
def tight_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    """One worker, a queue of one, a 3 s deadline (+5 s per further view) and small limits
    (at most 2**20 pixels a request, a 3 s quarantine): for overload and limits."""
    live = start_server(base_settings(
        tmp_path_factory.mktemp("tight-store"), workers=1, queue_depth=1, render_timeout_s=3.0,
        max_upload_bytes=256 * 2**10, max_faces=5_000, store_max_bytes=3_000, max_width=512,
        max_height=512, poison_ttl_s=3, max_request_pixels=2**20, frame_timeout_s=5.0,
    ))
    yield live
    stop_server(live)


@pytest.fixture
def client(server: LiveServer) -> Iterator[httpx.Client]:
    with server.client() as c:
        yield c

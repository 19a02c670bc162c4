"""What a worker actually runs as llvmpipe's rasterizer: Mesa names each thread it starts
``llvmpipe-<n>`` (``/proc/<pid>/task/*/comm``), so counting them checks the setting, the
automatic default and LP_NUM_THREADS all the way into the driver."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from liveserver import LiveServer, base_settings, start_server, stop_server

from service.settings import auto_llvmpipe_threads


def rasterizer_threads(pid: int) -> int:
    names = []
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            names.append(Path(f"/proc/{pid}/task/{task}/comm").read_text().strip())
        except FileNotFoundError:  # a thread that just ended
            pass
    return sum(name.startswith("llvmpipe-") for name in names)


def worker_pids(live: LiveServer) -> list[int]:
    live.wait_ready()
    pids = [pid for _, pid in live.worker_pids().values()]
    assert all(pid is not None for pid in pids)
    return [pid for pid in pids if pid is not None]


def llvmpipe(live: LiveServer) -> None:
    with live.client() as client:
        renderer = client.get("/readyz").json()["renderer"] or ""
    if "llvmpipe" not in renderer:
        pytest.skip(f"the workers render on {renderer!r}, not llvmpipe")


@pytest.fixture(scope="module")
def three_threads(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    live = start_server(base_settings(tmp_path_factory.mktemp("threads"), workers=1, llvmpipe_threads=3))
    yield live
    stop_server(live)


def test_by_default_each_worker_runs_the_automatic_thread_count(server: LiveServer) -> None:
    llvmpipe(server)
    assert server.settings.llvmpipe_threads is None
    expected = auto_llvmpipe_threads(os.cpu_count() or 1, server.settings.workers)
    assert [rasterizer_threads(pid) for pid in worker_pids(server)] == [expected] * server.settings.workers


def test_the_setting_overrides_the_automatic_count(three_threads: LiveServer) -> None:
    llvmpipe(three_threads)
    assert [rasterizer_threads(pid) for pid in worker_pids(three_threads)] == [3]

"""End-to-end latency and throughput of the bunny toon render at 1024² over HTTP.

Run as ``.venv/bin/python bench/http_bench.py [--runs N] [--requests M] [--rounds R]
[--llvmpipe-threads T]``. It starts two ``inkmesh serve`` subprocesses on free loopback
ports, one with 1 worker and one with 2, uploads the bunny to each once, warms every
worker, and renders the same request in this process (:class:`renderer.Renderer`, render
+ PNG encode at the service's level) as the baseline. Then

* latency: ``runs`` rounds of one in-process render, one HTTP render on the 1-worker
  server and one on the 2-worker server, interleaved so that background load on the
  machine hits all three alike (p50, p95 of each);
* throughput: ``rounds`` alternating bursts of ``requests`` renders, from 2 concurrent
  clients per worker, on each server (renders/s, median over rounds).

HTTP requests are ``POST /v1/meshes/{id}/render`` (the mesh already uploaded). Prints a
Markdown table and the issue's two targets: HTTP p50 <= 1.15 x in-process, 2-worker
throughput >= 1.7 x 1-worker. ``--llvmpipe-threads`` sets Mesa's LP_NUM_THREADS for the
baseline and ``INKMESH_LLVMPIPE_THREADS`` for the servers (default: Mesa's, one per CPU).
"""

from __future__ import annotations

import argparse
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import ExitStack, contextmanager
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
BUNNY = ROOT.parent / "shared" / "meshes" / "stanford-bunny.obj"
PARAMS = {"preset": "toon", "output": {"width": 1024, "height": 1024}}


def percentile(samples: list[float], q: float) -> float:
    ordered = sorted(samples)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def timed(fn: Callable[[], object]) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


@contextmanager
def server(workers: int, threads: int | None) -> Iterator[str]:
    """``inkmesh serve`` with ``workers`` workers; yields its base URL."""
    port = free_port()
    with tempfile.TemporaryDirectory() as store:
        env = {**os.environ, "INKMESH_STORE_DIR": store, "INKMESH_LOG_LEVEL": "warning",
               "INKMESH_QUEUE_DEPTH": str(8 * workers)}
        if threads:
            env["INKMESH_LLVMPIPE_THREADS"] = str(threads)
        exe = Path(sys.executable).with_name("inkmesh")
        proc = subprocess.Popen([str(exe), "serve", "--port", str(port), "--workers", str(workers)], env=env)
        try:
            url = f"http://127.0.0.1:{port}"
            wait_ready(url, proc)
            yield url
        finally:
            proc.terminate()
            proc.wait(30)


def wait_ready(url: str, proc: subprocess.Popen[bytes], timeout: float = 120.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end and proc.poll() is None:
        try:
            if httpx.get(url + "/readyz", timeout=5).status_code == 200:
                return
        except httpx.TransportError:
            pass
        time.sleep(0.1)
    raise SystemExit(f"inkmesh serve at {url} did not become ready")


class Target:
    """One server, the bunny uploaded, every worker holding it."""

    def __init__(self, url: str, workers: int) -> None:
        self.workers = workers
        self.client = httpx.Client(base_url=url, timeout=60, limits=httpx.Limits(max_connections=16))
        mesh_id = self.client.post("/v1/meshes", files={"mesh": (BUNNY.name, BUNNY.read_bytes())}).json()["id"]
        self.path = f"/v1/meshes/{mesh_id}/render"
        self.burst(4 * workers)

    def worker_seconds(self) -> tuple[float, float]:
        """(sum, count) of inkmesh_render_seconds{kind="render"}: time spent inside workers."""
        text = self.client.get("/metrics").text
        values = {}
        for key in ("sum", "count"):
            line = next(ln for ln in text.splitlines() if ln.startswith(f'inkmesh_render_seconds_{key}{{kind="render"}}'))
            values[key] = float(line.rsplit(" ", 1)[1])
        return values["sum"], values["count"]

    def render(self) -> None:
        self.client.post(self.path, json=PARAMS).raise_for_status()

    def burst(self, requests: int) -> float:
        """Renders/s for ``requests`` renders from 2 clients per worker."""
        with ThreadPoolExecutor(2 * self.workers) as pool:
            start = time.perf_counter()
            list(pool.map(lambda _: self.render(), range(requests)))
            return requests / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=40, help="interleaved latency rounds")
    parser.add_argument("--requests", type=int, default=40, help="renders per throughput burst")
    parser.add_argument("--rounds", type=int, default=3, help="throughput bursts per server")
    parser.add_argument("--llvmpipe-threads", type=int, default=None)
    args = parser.parse_args()
    if args.llvmpipe_threads:
        os.environ["LP_NUM_THREADS"] = str(args.llvmpipe_threads)  # before the context exists

    from api_schemas.request import RenderRequest
    from renderer import Renderer

    renderer = Renderer()
    prepared = renderer.load(BUNNY.read_bytes(), BUNNY.name)
    request = RenderRequest.model_validate(PARAMS)

    def local() -> None:
        renderer.render(prepared, request).png(level=1)

    with ExitStack() as stack:
        one = Target(stack.enter_context(server(1, args.llvmpipe_threads)), 1)
        two = Target(stack.enter_context(server(2, args.llvmpipe_threads)), 2)
        for _ in range(3):
            local()
        lat: dict[str, list[float]] = {"in-process": [], "HTTP, 1 worker": [], "HTTP, 2 workers": []}
        before = one.worker_seconds()
        for _ in range(args.runs):
            lat["in-process"].append(timed(local))
            lat["HTTP, 1 worker"].append(timed(one.render))
            lat["HTTP, 2 workers"].append(timed(two.render))
        after = one.worker_seconds()
        overhead = statistics.mean(lat["HTTP, 1 worker"]) - (after[0] - before[0]) / (after[1] - before[1])
        tput: dict[str, list[float]] = {"in-process": [], "HTTP, 1 worker": [], "HTTP, 2 workers": []}
        for _ in range(args.rounds):
            tput["in-process"].append(args.requests / sum(timed(local) for _ in range(args.requests)))
            tput["HTTP, 1 worker"].append(one.burst(args.requests))
            tput["HTTP, 2 workers"].append(two.burst(args.requests))
    renderer.close()

    base = percentile(lat["in-process"], 0.5)
    threads = args.llvmpipe_threads or "Mesa default (one per CPU)"
    print(f"\nbunny toon 1024x1024, PNG level 1, {os.cpu_count()} CPUs, llvmpipe threads: {threads}, "
          f"{renderer.info.renderer}\n")
    print("| path | p50 ms | p95 ms | renders/s | p50 / in-process |")
    print("|---|---:|---:|---:|---:|")
    for name, samples in lat.items():
        p50 = percentile(samples, 0.5)
        print(f"| {name} | {1e3 * p50:.1f} | {1e3 * percentile(samples, 0.95):.1f} | "
              f"{statistics.median(tput[name]):.2f} | {p50 / base:.2f} |")
    ratio = statistics.median(tput["HTTP, 2 workers"]) / statistics.median(tput["HTTP, 1 worker"])
    print(f"\nHTTP p50 / in-process p50, 1 worker: {percentile(lat['HTTP, 1 worker'], 0.5) / base:.2f} (target <= 1.15)")
    print(f"throughput 2 workers / 1 worker: {ratio:.2f} (target >= 1.7)")
    print(f"HTTP overhead, 1 worker (client time minus worker time, mean): {1e3 * overhead:.1f} ms")


if __name__ == "__main__":
    main()

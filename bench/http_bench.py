"""Render by id over HTTP against the same render in process; 1 and 2 workers' throughput.

Run as ``.venv/bin/python bench/http_bench.py [--runs N] [--requests M] [--rounds R]
[--clients C] [--llvmpipe-threads T] [--baseline DIR]``. It starts ``inkmesh serve``
subprocesses on free loopback ports (1 worker and 2 workers; with ``--baseline``, the same
pair again from another code tree, e.g. ``git archive main``), uploads fandisk and the
bunny to each once and warms every worker; the baseline of every row is the same render
in this process (:class:`renderer.Renderer`, render + PNG encode at the service's level).

* latency (issue 17, item 3): ``runs`` rounds, each one of every path in a shuffled order,
  so that background load hits all alike and no path always follows the same one: fandisk toon 256² and bunny toon 1024² in process and
  by id on each server; for fandisk also the bare round trip (``GET /healthz``) and the
  route without a render (the same POST answered 304 by ``If-None-Match``: JSON parse,
  validation, store lookup, ETag), which split the overhead into HTTP, route and pool.
* throughput (item 4): ``rounds`` alternating bursts of ``requests`` bunny 1024² renders
  from ``clients`` concurrent clients (default 4) on each server (renders/s, median).

Every row also gives CPU time per request (``/proc/<pid>/task/*/schedstat``, nanoseconds
of CPU each thread ran): of the API process (HTTP, validation, pool, transfer) and of its
workers (the render and the worker's side of the transfer). The box is shared: wall times
swing with other people's load, CPU times much less, so compare those across trees.

The 2-worker rows at one request at a time are the single-request latency of the default
thread count (``--baseline``: against the baseline tree's). ``--llvmpipe-threads`` sets
Mesa's LP_NUM_THREADS for the in-process baseline and ``INKMESH_LLVMPIPE_THREADS`` for the
servers (default: the service's own choice; Mesa's for the in-process renderer).
"""

from __future__ import annotations

import argparse
import os
import random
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
MESHES = ROOT.parent / "shared" / "meshes"
CASES = {"fandisk 256²": ("fandisk.obj", 256), "bunny 1024²": ("stanford-bunny.obj", 1024)}
THROUGHPUT_CASE = "bunny 1024²"


def params(size: int) -> dict[str, object]:
    return {"preset": "toon", "output": {"width": size, "height": size}}


def cpu_s(pid: int) -> float:
    """CPU seconds every thread of process ``pid`` has run (precise: the scheduler's sum)."""
    total = 0
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            total += int(Path(f"/proc/{pid}/task/{task}/schedstat").read_text().split()[0])
        except (FileNotFoundError, ProcessLookupError):
            pass
    return total / 1e9


def children(pid: int) -> list[int]:
    text = "".join(Path(f"/proc/{pid}/task/{t}/children").read_text() for t in os.listdir(f"/proc/{pid}/task"))
    return [int(c) for c in text.split()]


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
def server(tree: Path, workers: int, threads: int | None) -> Iterator[tuple[str, int]]:
    """``inkmesh serve`` of the code in ``tree`` with ``workers`` workers; yields its URL and pid."""
    port = free_port()
    with tempfile.TemporaryDirectory() as store:
        env = {**os.environ, "INKMESH_STORE_DIR": store, "INKMESH_LOG_LEVEL": "warning",
               "INKMESH_QUEUE_DEPTH": "64", "PYTHONPATH": str(tree)}
        if threads:
            env["INKMESH_LLVMPIPE_THREADS"] = str(threads)
        proc = subprocess.Popen([sys.executable, "-m", "service.cli", "serve", "--port", str(port),
                                 "--workers", str(workers)], env=env, cwd=tree)
        try:
            url = f"http://127.0.0.1:{port}"
            wait_ready(url, proc)
            yield url, proc.pid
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
    """One server, both meshes uploaded, every worker warm with them."""

    def __init__(self, address: tuple[str, int], workers: int, clients: int) -> None:
        url, self.pid = address
        self.workers, self.clients = workers, clients
        self.client = httpx.Client(base_url=url, timeout=60, limits=httpx.Limits(max_connections=16))
        self.paths: dict[str, str] = {}
        self.etags: dict[str, str] = {}
        for case, (name, size) in CASES.items():
            mesh = MESHES / name
            mesh_id = self.client.post("/v1/meshes", files={"mesh": (name, mesh.read_bytes())}).json()["id"]
            self.paths[case] = f"/v1/meshes/{mesh_id}/render"
            for _ in range(2 * workers):
                r = self.client.post(self.paths[case], json=params(size))
                r.raise_for_status()
            self.etags[case] = r.headers["etag"]
        self.burst(4 * workers)

    def cpu(self) -> tuple[float, float]:
        """CPU seconds so far of the API process and of its workers (every child)."""
        return cpu_s(self.pid), sum(cpu_s(c) for c in children(self.pid))

    def render(self, case: str) -> None:
        self.client.post(self.paths[case], json=params(CASES[case][1])).raise_for_status()

    def not_modified(self, case: str) -> None:
        r = self.client.post(self.paths[case], json=params(CASES[case][1]), headers={"If-None-Match": self.etags[case]})
        assert r.status_code == 304, r.status_code

    def healthz(self) -> None:
        self.client.get("/healthz").raise_for_status()

    def burst(self, requests: int) -> float:
        """Renders/s for ``requests`` bunny renders from ``clients`` concurrent clients."""
        with ThreadPoolExecutor(self.clients) as pool:
            start = time.perf_counter()
            list(pool.map(lambda _: self.render(THROUGHPUT_CASE), range(requests)))
            return requests / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=30, help="interleaved latency rounds")
    parser.add_argument("--requests", type=int, default=24, help="renders per throughput burst")
    parser.add_argument("--rounds", type=int, default=3, help="throughput bursts per server")
    parser.add_argument("--clients", type=int, default=4, help="concurrent clients of a throughput burst")
    parser.add_argument("--llvmpipe-threads", type=int, default=None)
    parser.add_argument("--baseline", type=Path, default=None, help="another code tree, measured alike")
    args = parser.parse_args()
    if args.llvmpipe_threads:
        os.environ["LP_NUM_THREADS"] = str(args.llvmpipe_threads)  # before the context exists

    from api_schemas.request import RenderRequest
    from renderer import Renderer

    renderer = Renderer()
    local: dict[str, Callable[[], object]] = {}
    for case, (name, size) in CASES.items():
        prepared = renderer.load((MESHES / name).read_bytes(), name)
        request = RenderRequest.model_validate(params(size))
        local[case] = lambda p=prepared, r=request: renderer.render(p, r).png(level=1)
    trees = {"now": ROOT} | ({"baseline": args.baseline.resolve()} if args.baseline else {})

    with ExitStack() as stack:
        targets = {(tree, w): Target(stack.enter_context(server(path, w, args.llvmpipe_threads)), w, args.clients)
                   for tree, path in trees.items() for w in (1, 2)}
        for fn in local.values():
            for _ in range(3):
                fn()
        paths: dict[str, tuple[Callable[[], object], Target | None]] = {}
        for case in CASES:
            paths[f"{case} | in process"] = local[case], None
            for (tree, w), t in targets.items():
                paths[f"{case} | {tree}, {w} worker{'s' if w > 1 else ''}"] = (lambda t=t, c=case: t.render(c)), t
        first = next(iter(CASES))
        for tree in trees:
            t = targets[(tree, 1)]
            paths[f"{first} | {tree}, 1 worker: GET /healthz"] = t.healthz, t
            paths[f"{first} | {tree}, 1 worker: 304, no render"] = (lambda t=t: t.not_modified(first)), t
        lat: dict[str, list[float]] = {name: [] for name in paths}
        cpu: dict[str, list[tuple[float, float]]] = {name: [] for name in paths}
        rng = random.Random(0)
        for _ in range(args.runs):
            order = list(paths)
            rng.shuffle(order)  # no path always right after another (the one before leaves caches, wake-ups)
            for name in order:
                fn, target = paths[name]
                before = target.cpu() if target else (time.process_time(), 0.0)
                lat[name].append(timed(fn))
                after = target.cpu() if target else (time.process_time(), 0.0)
                cpu[name].append((after[0] - before[0], after[1] - before[1]))
        tput: dict[tuple[str, int], list[float]] = {key: [] for key in targets}
        busy: dict[tuple[str, int], list[float]] = {key: [] for key in targets}
        for _ in range(args.rounds):
            for key, t in targets.items():
                before = t.cpu()
                tput[key].append(t.burst(args.requests))
                after = t.cpu()
                busy[key].append((after[0] + after[1] - before[0] - before[1]) / args.requests)
    renderer.close()

    threads = args.llvmpipe_threads or "the service's default"
    print(f"\ntoon preset, PNG level 1, {os.cpu_count()} CPUs, llvmpipe threads: {threads}, "
          f"{renderer.info.renderer}; medians of {args.runs} interleaved rounds\n")
    print("| case | path | p50 ms | p95 ms | p50 − in process, ms | p50 / in process | API CPU ms | worker CPU ms |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for name, samples in lat.items():
        case, path = name.split(" | ")
        base = percentile(lat[f"{case} | in process"], 0.5)
        p50 = percentile(samples, 0.5)
        extra = "" if ":" in path else f"{1e3 * (p50 - base):+.1f} | {p50 / base:.2f}"
        api, work = (1e3 * statistics.median(c[i] for c in cpu[name]) for i in (0, 1))
        print(f"| {case} | {path} | {1e3 * p50:.1f} | {1e3 * percentile(samples, 0.95):.1f} | "
              f"{extra or ' | '} | {api:.2f} | {work:.2f} |")
    print("\n(in process: its CPU ms are in the API column, all threads of this process)")
    print(f"\n{THROUGHPUT_CASE} throughput, {args.clients} concurrent clients, medians of {args.rounds} bursts "
          f"of {args.requests}\n")
    print("| tree | 1 worker renders/s | 2 workers renders/s | 2 / 1 | CPU ms per render, 1 worker | 2 workers |")
    print("|---|---:|---:|---:|---:|---:|")
    for tree in trees:
        one, two = (statistics.median(tput[(tree, w)]) for w in (1, 2))
        c1, c2 = (1e3 * statistics.median(busy[(tree, w)]) for w in (1, 2))
        print(f"| {tree} | {one:.2f} | {two:.2f} | {two / one:.2f} | {c1:.1f} | {c2:.1f} |")
    print("\ntargets: fandisk 256² HTTP − in process <= 4 ms; bunny 1024² HTTP / in process <= 1.05; "
          "2 / 1 workers >= 1.6")


if __name__ == "__main__":
    main()

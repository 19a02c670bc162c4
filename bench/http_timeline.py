"""Where the wall time of one render by id goes: the gap between each hand-off.

Run as ``.venv/bin/python bench/http_timeline.py [--requests N] [--tree DIR]``. It starts
``inkmesh serve`` (1 worker) of the code in ``DIR`` (default: this tree) with
``INKMESH_TIMELINE`` set (:mod:`service.timeline`: the API process and its worker append
``CLOCK_MONOTONIC`` stamps at each hand-off to one file), uploads fandisk and the bunny,
warms the worker, then sends ``N`` renders by id of each case one at a time, stamping the
client's send and receive on the same clock. A request's stamps are the ones between its
client stamps; per span between two stamps (the hops grouped, :data:`SPANS`) it prints the
median over the requests, then each stamp's median time after the client's send.

Hops, in order: client -> API (``api.in``: the outermost middleware runs) -> route ->
``pool.run`` -> job pickled and written to the pipe (``pool.sent``) -> the worker's recv
returns (``worker.recv``) -> render starts / ends / PNG encoded -> reply packed into the
reply buffer -> written to the pipe (``worker.sent``) -> the pool side reads it
(``reader.recv``) -> body read back (``reader.unpacked``) -> the loop runs the message
(``pool.message``) -> the route resumes (``pool.resumed``) -> response body to the server
(``api.body``, ``api.sent``) -> the client has the whole response (``client.recv``).
A span whose stamps the tree does not make is left out.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from bench.http_bench import CASES, MESHES, params, server  # noqa: E402

ORDER = ["client.send", "api.in", "pool.run", "pool.sent", "worker.recv", "worker.render", "worker.rendered",
         "worker.encoded", "worker.handled", "worker.packed", "worker.sent", "reader.recv", "reader.unpacked",
         "pool.message", "pool.resumed", "api.body", "api.sent", "client.recv"]


def now_ns() -> int:
    return time.clock_gettime_ns(time.CLOCK_MONOTONIC)


def read_stamps(path: Path) -> list[tuple[int, str]]:
    stamps = []
    for line in path.read_text().splitlines():
        event, ns = line.split()
        stamps.append((int(ns), event))
    return sorted(stamps)


def per_request(stamps: list[tuple[int, str]], windows: list[tuple[int, int]]) -> list[dict[str, int]]:
    """Each request's events (the first of each name) between its client send and receive."""
    out = []
    for start, end in windows:
        events = {"client.send": start}
        for ns, event in stamps:
            if start <= ns <= end:
                events.setdefault(event, ns)
        events["client.recv"] = end
        out.append(events)
    return out


SPANS = [  # (name, from, to): the hand-offs grouped, each a median of its own
    ("client -> API: httpx, loopback, uvicorn h11, Starlette", "client.send", "api.in"),
    ("API: middlewares, route, FastAPI dependencies, body, store, ETag", "api.in", "pool.run"),
    ("job -> worker: dispatch, pickle, pipe, wake-up, unpickle", "pool.run", "worker.recv"),
    ("worker: recv -> render", "worker.recv", "worker.render"),
    ("worker: render", "worker.render", "worker.rendered"),
    ("worker: PNG/SVG encode", "worker.rendered", "worker.encoded"),
    ("worker: log, reply into the buffer", "worker.encoded", "worker.packed"),
    ("reply -> loop: pipe, wake-up(s), unpickle, pread", "worker.packed", "pool.message"),
    ("loop: reply -> route resumes", "pool.message", "pool.resumed"),
    ("API: Response, middlewares' send", "pool.resumed", "api.body"),
    ("API -> client: write, wake-up, httpx parse", "api.body", "client.recv"),
    ("total", "client.send", "client.recv"),
]


def table(case: str, requests: list[dict[str, int]]) -> None:
    print(f"\n{case}: medians of {len(requests)} requests\n")
    print("| hop | median ms |")
    print("|---|---:|")
    for name, a, b in SPANS:
        gaps = [(r[b] - r[a]) / 1e6 for r in requests if a in r and b in r]
        if gaps:
            print(f"| {name} | {statistics.median(gaps):.3f} |")
    names = {e for r in requests for e in r if all(e in q for q in requests)}
    order = sorted(names, key=lambda e: statistics.median(r[e] - r["client.send"] for r in requests))
    print("\nevery stamp, median ms after the client's send: "
          + ", ".join(f"{e} {statistics.median((r[e] - r['client.send']) / 1e6 for r in requests):.2f}" for e in order))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--requests", type=int, default=40)
    parser.add_argument("--tree", type=Path, default=ROOT)
    args = parser.parse_args()
    import httpx

    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "timeline"
        os.environ["INKMESH_TIMELINE"] = str(log)
        with server(args.tree.resolve(), 1, None) as (url, _pid), httpx.Client(base_url=url, timeout=60) as client:
            paths = {}
            for case, (name, size) in CASES.items():
                mesh = MESHES / name
                mesh_id = client.post("/v1/meshes", files={"mesh": (name, mesh.read_bytes())}).json()["id"]
                paths[case] = f"/v1/meshes/{mesh_id}/render"
                for _ in range(5):
                    client.post(paths[case], json=params(size)).raise_for_status()
            windows: dict[str, list[tuple[int, int]]] = {case: [] for case in CASES}
            for _ in range(args.requests):
                for case, (_name, size) in CASES.items():
                    time.sleep(0.02)  # the stamps of the last request are written
                    start = now_ns()
                    client.post(paths[case], json=params(size)).raise_for_status()
                    windows[case].append((start, now_ns()))
            time.sleep(0.2)
        stamps = read_stamps(log)
    print(f"tree {args.tree.resolve()}, 1 worker, {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}")
    for case in CASES:
        table(case, per_request(stamps, windows[case]))


if __name__ == "__main__":
    main()

"""Soak test (a benchmark; its 30-second version runs in the suite): N clients for T seconds
against a real ``inkmesh serve`` while a random worker is SIGKILLed every K seconds.

The clients mix renders by id (PNG and SVG), one-shot renders, uploads, bad uploads and
bad params. Printed: per kind of request, the answers by status, p50 and p99 latency;
requests lost (no answer: a transport error or a timeout); answers outside the kind's
expected set; 500s; the RSS of the server and of its workers at start and end. The exit
status is 0 only when the targets hold: 0 lost, 0 unexpected, 0 × 500, server RSS growth
under ``--max-rss-growth-mb``.

    PYTHONPATH=. .venv/bin/python bench/soak.py --duration 300 --clients 8 --workers 2 --kill-every 20
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import httpx

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"
CUBE = b"".join(f"v {x} {y} {z}\n".encode() for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)) + (
    b"f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n")
EXPECTED: dict[str, set[int]] = {
    "render_id_png": {200}, "render_id_svg": {200}, "one_shot": {200}, "upload": {200, 201},
    "bad_upload": {400}, "bad_params": {422},
}
WEIGHTS = {"render_id_png": 4, "render_id_svg": 2, "one_shot": 2, "upload": 1, "bad_upload": 1, "bad_params": 1}
HOSTILE = ['{"output": {"width": -1}}', "[" * 5000, '{"output": {"width": ' + "9" * 5000 + "}}", '{"output": ',
           '{"fill": {"mode": "nope"}}']


@dataclass
class Tally:
    statuses: dict[str, Counter[str]] = field(default_factory=lambda: defaultdict(Counter))
    latencies: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))
    lock: threading.Lock = field(default_factory=threading.Lock)

    def add(self, kind: str, status: str, seconds: float) -> None:
        with self.lock:
            self.statuses[kind][status] += 1
            self.latencies[kind].append(seconds)


def rss_mib(pid: int) -> float:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0.0


def worker_pids(server: int) -> list[int]:
    """The server's render workers: its spawned children (not multiprocessing's resource tracker)."""
    pids = []
    for task in Path(f"/proc/{server}/task").iterdir():
        try:
            children = (task / "children").read_text().split()
        except OSError:
            continue
        for child in map(int, children):
            try:
                cmdline = Path(f"/proc/{child}/cmdline").read_bytes()
            except OSError:
                continue
            if b"spawn_main" in cmdline:
                pids.append(child)
    return sorted(set(pids))


def one_request(client: httpx.Client, kind: str, mesh_id: str, rng: random.Random) -> httpx.Response:
    size = {"width": rng.randint(96, 320), "height": rng.randint(96, 320)}
    if kind == "render_id_png":
        return client.post(f"/v1/meshes/{mesh_id}/render", json={"preset": rng.choice(["toon", "technical"]),
                                                                 "output": size})
    if kind == "render_id_svg":
        return client.post(f"/v1/meshes/{mesh_id}/render", json={"preset": "technical", "output": {**size, "format": "svg"}})
    if kind == "one_shot":
        return client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps({"output": size})})
    if kind == "upload":
        mesh = CUBE + f"# soak {rng.getrandbits(64)}\n".encode()
        return client.post("/v1/meshes", files={"mesh": ("cube.obj", mesh)})
    if kind == "bad_upload":
        return client.post("/v1/meshes", files={"mesh": ("junk.obj", b"this is not a mesh\n" * rng.randint(1, 50))})
    return client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": rng.choice(HOSTILE)})


def client_loop(url: str, mesh_id: str, end: float, seed: int, tally: Tally, timeout: float) -> None:
    rng = random.Random(seed)
    kinds, weights = list(WEIGHTS), list(WEIGHTS.values())
    with httpx.Client(base_url=url, timeout=timeout) as client:
        while time.monotonic() < end:
            kind = rng.choices(kinds, weights)[0]
            started = time.perf_counter()
            try:
                status = str(one_request(client, kind, mesh_id, rng).status_code)
            except httpx.HTTPError as exc:
                status = f"lost ({type(exc).__name__})"
            tally.add(kind, status, time.perf_counter() - started)


def killer(server: int, end: float, every: float, kills: list[int], rng: random.Random) -> None:
    next_kill = time.monotonic() + every
    while time.monotonic() < end:
        time.sleep(0.1)
        if time.monotonic() < next_kill:
            continue
        next_kill += every
        pids = worker_pids(server)
        if pids:
            victim = rng.choice(pids)
            try:
                os.kill(victim, signal.SIGKILL)
                kills.append(victim)
            except ProcessLookupError:
                pass


def free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def start_server(workers: int, store: Path) -> tuple[subprocess.Popen[bytes], str]:
    port = free_port()
    env = {**os.environ, "INKMESH_STORE_DIR": str(store), "INKMESH_WORKERS": str(workers),
           "INKMESH_PORT": str(port), "INKMESH_LOG_LEVEL": "warning", "INKMESH_LLVMPIPE_THREADS": "1"}
    exe = Path(sys.executable).with_name("inkmesh")
    command = [str(exe)] if exe.exists() else [sys.executable, "-m", "service.cli"]
    proc = subprocess.Popen([*command, "serve"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}"
    end = time.monotonic() + 120
    while time.monotonic() < end:
        try:
            if httpx.get(url + "/readyz", timeout=5).status_code == 200:
                return proc, url
        except httpx.TransportError:
            pass
        if proc.poll() is not None:
            raise SystemExit(f"soak: inkmesh serve exited with {proc.returncode}")
        time.sleep(0.2)
    proc.kill()
    raise SystemExit("soak: inkmesh serve not ready in 120 s")


def percentile(values: list[float], q: float) -> float:
    if not values:
        return 0.0
    return statistics.quantiles(values, n=100, method="inclusive")[q - 1] if len(values) > 1 else values[0]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=300.0, help="seconds of load")
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--kill-every", type=float, default=20.0, help="seconds between worker kills (0: none)")
    parser.add_argument("--timeout", type=float, default=60.0, help="client timeout per request, seconds")
    parser.add_argument("--max-rss-growth-mb", type=float, default=50.0)
    parser.add_argument("--seed", type=int, default=13)
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="inkmesh-soak-") as tmp:
        proc, url = start_server(args.workers, Path(tmp) / "store")
        try:
            mesh = (MESHES / "suzanne.obj").read_bytes() if (MESHES / "suzanne.obj").exists() else CUBE
            mesh_id = httpx.post(url + "/v1/meshes", files={"mesh": ("mesh.obj", mesh)}, timeout=60).json()["id"]
            for _ in range(4):  # warm both the API process and the workers' caches
                httpx.post(f"{url}/v1/meshes/{mesh_id}/render", json={"output": {"width": 128, "height": 128}}, timeout=60)
            rss_start = rss_mib(proc.pid), {p: rss_mib(p) for p in worker_pids(proc.pid)}
            tally, kills = Tally(), []
            end = time.monotonic() + args.duration
            threads = [threading.Thread(target=client_loop, args=(url, mesh_id, end, args.seed + n, tally, args.timeout))
                       for n in range(args.clients)]
            if args.kill_every > 0:
                threads.append(threading.Thread(target=killer, args=(proc.pid, end, args.kill_every, kills,
                                                                     random.Random(args.seed))))
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            time.sleep(1.0)
            rss_end = rss_mib(proc.pid), {p: rss_mib(p) for p in worker_pids(proc.pid)}
            metrics = httpx.get(url + "/metrics", timeout=30).text
        finally:
            proc.send_signal(signal.SIGTERM)
            try:
                _, stderr = proc.communicate(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                _, stderr = proc.communicate()

    lost = unexpected = errors_500 = total = 0
    print(f"soak: {args.clients} clients, {args.workers} workers, {args.duration:g} s, "
          f"a worker SIGKILLed every {args.kill_every:g} s ({len(kills)} kills)\n")
    print("| kind | requests | answers | p50 ms | p99 ms |")
    print("|---|---|---|---|---|")
    for kind in WEIGHTS:
        statuses, latencies = tally.statuses[kind], tally.latencies[kind]
        total += sum(statuses.values())
        for status, count in statuses.items():
            if status.startswith("lost"):
                lost += count
            elif int(status) not in EXPECTED[kind]:
                unexpected += count
            if status == "500":
                errors_500 += count
        answers = ", ".join(f"{s}: {c}" for s, c in sorted(statuses.items()))
        print(f"| {kind} | {sum(statuses.values())} | {answers} | {1000 * percentile(latencies, 50):.0f} | "
              f"{1000 * percentile(latencies, 99):.0f} |")
    retries = sum(float(line.split()[-1]) for line in metrics.splitlines() if line.startswith("inkmesh_job_retries_total"))
    restarts = sum(float(line.split()[-1]) for line in metrics.splitlines()
                   if line.startswith("inkmesh_worker_restarts_total"))
    growth = rss_end[0] - rss_start[0]
    print(f"\nrequests {total}, lost {lost}, unexpected {unexpected}, 500s {errors_500}; "
          f"jobs retried after a kill {retries:.0f}, worker restarts {restarts:.0f}")
    print(f"server RSS {rss_start[0]:.0f} -> {rss_end[0]:.0f} MiB ({growth:+.0f}); workers "
          f"{' '.join(f'{v:.0f}' for v in rss_start[1].values())} -> {' '.join(f'{v:.0f}' for v in rss_end[1].values())} MiB")
    if b"Traceback" in stderr:
        print("\nserver stderr had a traceback:\n" + stderr.decode(errors="replace")[-3000:])
    ok = lost == 0 and unexpected == 0 and errors_500 == 0 and growth < args.max_rss_growth_mb and b"Traceback" not in stderr
    print("\nsoak: " + ("all targets met" if ok else "TARGETS MISSED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

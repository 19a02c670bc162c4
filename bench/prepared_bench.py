"""Cold render by id of a big mesh on a worker that does not hold it (issue 17, item 6):
from the store's prepared entry vs parsing the mesh again, over HTTP, interleaved.

    PYTHONPATH=. .venv/bin/python bench/prepared_bench.py [--level 8] [--rounds 5] [--size 1024]
        [--cache /tmp/inkmesh-growth]

The mesh is ``bench/mesh_growth.py``'s icosphere (level 8: 1,310,720 faces, scan-like noise;
a 25 MB binary PLY), made once under ``--cache``. Two ``inkmesh serve`` processes share one
disk store directory, each with one worker holding at most one mesh
(``INKMESH_WORKER_CACHE_SIZE=1``):

  parse    ``INKMESH_STORE_PREPARED=false``: the worker parses the file and computes the
           features, as every worker did before prepared meshes were shared
  shared   ``INKMESH_STORE_PREPARED=true``: the worker reads the prepared entry the upload wrote

Per round and server, untimed, the bunny is rendered by id (its worker drops the big mesh:
it now holds none of it, as a respawned worker or another replica); then timed: ``cold``,
the big mesh's render by id (``POST /v1/meshes/{id}/render``, the toon preset at
``--size``²), and ``warm``, the same again (the worker holds it: the render alone). The
servers alternate which goes first. Medians in ms; ``cold - warm`` is what getting the mesh
ready costs.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from pathlib import Path

import httpx

sys.path.insert(0, str(Path(__file__).resolve().parent))
from http_bench import MESHES, free_port, wait_ready  # noqa: E402

BUNNY = MESHES / "stanford-bunny.obj"
from mesh_growth import noisy_sphere  # noqa: E402


@contextmanager
def server(store: Path, shared: bool) -> Iterator[httpx.Client]:
    """``inkmesh serve``, one worker caching one mesh, on the shared ``store``."""
    port = free_port()
    env = {**os.environ, "INKMESH_STORE_DIR": str(store), "INKMESH_LOG_LEVEL": "warning",
           "INKMESH_WORKER_CACHE_SIZE": "1", "INKMESH_STORE_PREPARED": "true" if shared else "false",
           "INKMESH_RENDER_TIMEOUT_S": "120"}
    exe = Path(sys.executable).with_name("inkmesh")
    proc = subprocess.Popen([str(exe), "serve", "--port", str(port), "--workers", "1"], env=env)
    try:
        url = f"http://127.0.0.1:{port}"
        wait_ready(url, proc)
        with httpx.Client(base_url=url, timeout=300) as client:
            yield client
    finally:
        proc.terminate()
        proc.wait(30)


def upload(client: httpx.Client, path: Path) -> str:
    r = client.post("/v1/meshes", files={"mesh": (path.name, path.read_bytes())})
    r.raise_for_status()
    mesh_id: str = r.json()["id"]
    return mesh_id


def timed_ms(client: httpx.Client, mesh_id: str, params: dict[str, object]) -> float:
    start = time.perf_counter()
    client.post(f"/v1/meshes/{mesh_id}/render", json=params).raise_for_status()
    return 1000 * (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=8, help="icosphere subdivision (8: 1,310,720 faces)")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--cache", type=Path, default=Path("/tmp/inkmesh-growth"))
    args = parser.parse_args()
    big = noisy_sphere(args.level, args.cache)
    params = {"preset": "toon", "output": {"width": args.size, "height": args.size}}
    small = {"output": {"width": 64, "height": 64}}
    with tempfile.TemporaryDirectory() as store, ExitStack() as stack:
        shared = stack.enter_context(server(Path(store), shared=True))
        big_id, bunny_id = upload(shared, big), upload(shared, BUNNY)  # the upload writes the prepared entries
        prep = Path(store) / f"{big_id}.prep"
        print(f"mesh {big.name}: {big.stat().st_size:,} bytes; prepared entry {prep.stat().st_size:,} bytes",
              file=sys.stderr)
        parse = stack.enter_context(server(Path(store), shared=False))  # started after: its index has both
        targets = {"parse": parse, "shared": shared}
        times: dict[str, dict[str, list[float]]] = {k: {"cold": [], "warm": []} for k in targets}
        for round_ in range(args.rounds + 1):  # round 0 warms both up, untimed
            order = list(targets) if round_ % 2 else list(reversed(targets))
            for name in order:
                client = targets[name]
                timed_ms(client, bunny_id, small)  # the worker drops the big mesh
                cold, warm = timed_ms(client, big_id, params), timed_ms(client, big_id, params)
                if round_:
                    times[name]["cold"].append(cold)
                    times[name]["warm"].append(warm)
    med = {k: {c: statistics.median(v) for c, v in t.items()} for k, t in times.items()}
    print(f"\n## Cold render by id, {big.name} (toon, {args.size}², one worker), median of {args.rounds} (ms)\n")
    print("| worker gets the mesh by | cold render | warm render | cold - warm (getting it ready) |")
    print("|---|---:|---:|---:|")
    for name, label in (("parse", "parsing it (before)"), ("shared", "the store's prepared entry")):
        m = med[name]
        print(f"| {label} | {m['cold']:,.0f} | {m['warm']:,.0f} | {m['cold'] - m['warm']:,.0f} |")
    ratio = med["shared"]["cold"] / med["parse"]["cold"]
    ready = (med["shared"]["cold"] - med["shared"]["warm"]) / (med["parse"]["cold"] - med["parse"]["warm"])
    print(f"\ncold render, shared / parse: {ratio:.2f}x (target <= 0.30x); "
          f"getting the mesh ready, shared / parse: {ready:.2f}x")


if __name__ == "__main__":
    main()

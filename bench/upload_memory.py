"""Peak memory of the API process over one upload (issue 17, item 5: uploads stream to the
store instead of being held twice in memory), this tree vs another, interleaved.

    PYTHONPATH=. .venv/bin/python bench/upload_memory.py --baseline DIR [--level 8] [--rounds 3]

``DIR`` is another code tree (``git archive <commit> | tar -x -C DIR``). Each tree serves
from its own ``inkmesh serve`` (one worker, its own empty store); per round and tree a new
copy of ``bench/mesh_growth.py``'s icosphere (level 8: a 25 MB binary PLY; a header comment
per round and tree, so each upload is new and parsed) is uploaded to ``POST /v1/meshes``.
Around it the API process's peak RSS is reset (``/proc/PID/clear_refs``, 5) and read
(``VmHWM``), so ``peak - RSS before`` is what that upload made the API process hold at
once (the worker, another process, is not counted). Medians in MB.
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
from http_bench import free_port, wait_ready  # noqa: E402
from mesh_growth import noisy_sphere  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def status_kb(pid: int, field: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    raise KeyError(field)


@contextmanager
def server(tree: Path) -> Iterator[tuple[httpx.Client, int]]:
    """``inkmesh serve`` from ``tree``, one worker; yields a client and the API process's pid."""
    port = free_port()
    with tempfile.TemporaryDirectory() as store:
        env = {**os.environ, "PYTHONPATH": str(tree), "INKMESH_STORE_DIR": store, "INKMESH_LOG_LEVEL": "warning",
               "INKMESH_RENDER_TIMEOUT_S": "120"}
        proc = subprocess.Popen([sys.executable, "-m", "service.cli", "serve", "--port", str(port), "--workers", "1"],
                                env=env, cwd=tree)
        try:
            url = f"http://127.0.0.1:{port}"
            wait_ready(url, proc)
            with httpx.Client(base_url=url, timeout=300) as client:
                yield client, proc.pid
        finally:
            proc.terminate()
            proc.wait(30)


def upload_peak_mb(client: httpx.Client, pid: int, name: str, data: bytes) -> float:
    Path(f"/proc/{pid}/clear_refs").write_text("5")  # VmHWM := VmRSS
    before = status_kb(pid, "VmRSS")
    client.post("/v1/meshes", files={"mesh": (name, data)}).raise_for_status()
    time.sleep(0.2)
    return (status_kb(pid, "VmHWM") - before) / 1024


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, required=True, help="another code tree")
    parser.add_argument("--level", type=int, default=8)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--cache", type=Path, default=Path("/tmp/inkmesh-growth"))
    args = parser.parse_args()
    path = noisy_sphere(args.level, args.cache)
    data = path.read_bytes()
    trees = {"baseline": args.baseline.resolve(), "this tree": ROOT}
    peaks: dict[str, list[float]] = {k: [] for k in trees}
    with ExitStack() as stack:
        servers = {k: stack.enter_context(server(t)) for k, t in trees.items()}
        for round_ in range(args.rounds + 1):  # round 0 warms both up, untimed
            order = list(servers) if round_ % 2 else list(reversed(servers))
            for name in order:
                client, pid = servers[name]
                unique = data.replace(b"comment ", f"comment {name} {round_} ".encode(), 1)
                peak = upload_peak_mb(client, pid, path.name, unique)
                if round_:
                    peaks[name].append(peak)
    print(f"\n## API process peak RSS over one upload of {path.name} ({len(data) / 2**20:.1f} MB), "
          f"median of {args.rounds} (MB)\n")
    print("| tree | peak RSS - RSS before |")
    print("|---|---:|")
    for name, values in peaks.items():
        print(f"| {name} | {statistics.median(values):.1f} |")


if __name__ == "__main__":
    main()

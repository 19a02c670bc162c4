"""Peak memory of one render worker for the largest outputs the service allows (not a test).

Each case runs in a fresh ``spawn``ed process exactly as a pool worker does (``Worker``:
EGL context, warm-up, the job with its SVG size check) and reports the process's peak RSS
(``ru_maxrss``) after start and after the job, and the output's size.

    PYTHONPATH=. .venv/bin/python bench/worker_memory.py [--mesh stanford-bunny.obj] [--size 4096]
"""

from __future__ import annotations

import argparse
import multiprocessing
import resource
from pathlib import Path
from typing import Any

from api_schemas.request import RenderRequest
from renderer.mesh import content_hash, detect_format
from service.pool.protocol import Failed, Job, Rendered, WorkerConfig
from service.pool.worker import Worker

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"
CASES: dict[str, dict[str, Any]] = {
    "png toon": {"preset": "toon"},
    "png technical": {"preset": "technical"},
    "svg technical": {"preset": "technical", "output": {"format": "svg"}},
    "svg wireframe + hidden": {"preset": "technical", "output": {"format": "svg"},
                               "lines": {"wireframe": {"enabled": True}, "hidden": {"mode": "dashed"}}},
}


def one(name: str, mesh: Path, size: int, max_svg_bytes: int, out: Any) -> None:
    config = WorkerConfig(index=0, cache_size=2, max_faces=2_000_000, stencil_max_faces=50_000,
                          max_bytes=64 * 2**20, memory_mb=0, egl_device=None, llvmpipe_threads=None, png_level=1,
                          fault_injection=False, max_svg_bytes=max_svg_bytes)
    worker = Worker(config)
    started = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    params = dict(CASES[name])
    params["output"] = {**params.get("output", {}), "width": size, "height": size}
    data = mesh.read_bytes()
    fmt = detect_format(mesh.name)
    job = Job("render", content_hash(data, fmt), fmt, data, RenderRequest.model_validate(params))
    reply = worker.handle(job)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    result = len(reply.body) if isinstance(reply, Rendered) else (reply.error if isinstance(reply, Failed) else "?")
    out.send((started // 1024, peak // 1024, result))
    worker.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default="stanford-bunny.obj")
    parser.add_argument("--size", type=int, default=4096)
    parser.add_argument("--max-svg-bytes", type=int, default=64 * 2**20)
    args = parser.parse_args()
    ctx = multiprocessing.get_context("spawn")
    print(f"| case ({args.mesh}, {args.size}²) | RSS after start, MiB | peak RSS, MiB | output bytes |")
    print("|---|---|---|---|")
    for name in CASES:
        parent, child = ctx.Pipe()
        proc = ctx.Process(target=one, args=(name, MESHES / args.mesh, args.size, args.max_svg_bytes, child))
        proc.start()
        started, peak, result = parent.recv()
        proc.join()
        shown = f"{result:,}" if isinstance(result, int) else result
        print(f"| {name} | {started} | {peak} | {shown} |", flush=True)


if __name__ == "__main__":
    main()

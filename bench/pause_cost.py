"""What a pause costs the next frame (benchmark, not a test): frames of a continuous run
against the first frames after a pause, as ``peers.py`` measures every renderer (a few
frames per round, the other peers running in between).

    .venv/bin/python bench/pause_cost.py [--runs 10] [--pause 0.3] [--size 1024] [--presets toon lambert]

For each preset: the median of ``--runs`` back-to-back frames, then of ``--runs`` frames each
the first after ``--pause`` seconds asleep and after as long busy-waiting (the process on
its core throughout), with this process's CPU time and its minor page faults per frame.
"""

from __future__ import annotations

import argparse
import resource
import statistics
import time
from pathlib import Path

from api_schemas.request import RenderRequest
from renderer import Renderer

MESH = Path(__file__).resolve().parents[2] / "shared" / "meshes" / "stanford-bunny.obj"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--pause", type=float, default=0.3)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--presets", nargs="+", default=["toon", "lambert"])
    args = parser.parse_args()
    renderer = Renderer()
    prepared = renderer.load(MESH.read_bytes(), MESH.name)

    def frame(request: RenderRequest) -> tuple[float, float, float]:
        before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        t, c = time.perf_counter(), time.process_time()
        _ = renderer.render(prepared, request).image
        faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before
        return 1000 * (time.perf_counter() - t), 1000 * (time.process_time() - c), float(faults)

    def busy(seconds: float) -> None:
        end = time.perf_counter() + seconds
        while time.perf_counter() < end:
            pass

    print(f"\n## {renderer.info.renderer}; bunny {args.size}², AA 1, medians of {args.runs} frames\n")
    print("| preset | frames | ms | CPU ms | page faults |")
    print("|---|---|---:|---:|---:|")
    for preset in args.presets:
        request = RenderRequest.model_validate(
            {"preset": preset, "output": {"width": args.size, "height": args.size, "antialias": 1}})
        for _ in range(3):
            frame(request)
        rows = {"back to back": [frame(request) for _ in range(args.runs)]}
        for label, wait in ((f"first after {args.pause} s asleep", time.sleep),
                            (f"first after {args.pause} s busy-waiting", busy)):
            rows[label] = []
            for _ in range(args.runs):
                wait(args.pause)
                rows[label].append(frame(request))
        for label, samples in rows.items():
            ms, cpu, faults = (statistics.median(col) for col in zip(*samples, strict=True))
            print(f"| {preset} | {label} | {ms:.1f} | {cpu:.1f} | {faults:.0f} |")
    renderer.close()


if __name__ == "__main__":
    main()

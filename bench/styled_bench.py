"""Stroke-styled renders (issue 14 item 9), this tree against a baseline tree, interleaved.

    .venv/bin/python bench/styled_bench.py [--baseline DIR] [--rounds 9] [--size 1024]

The bunny at ``--size``², each code tree in its own process (``tree_child.py``), every case
warmed once, then rounds that interleave trees and cases. Per case the median wall time and
the median CPU time of the child process (``time.process_time``: llvmpipe's rasteriser
threads included, so it moves less than the wall clock when other work shares the box):

  lambert frame       the bare Lambert pass (``preset = lambert``, antialias 1), no encode
  styled frame        the default toon request with the silhouette stroke-styled (taper,
                      thickness by depth), antialias 1, no encode
  unstyled svg        the default request as SVG, written
  styled svg          the styled request as SVG, written

Targets: styled frame / lambert frame <= 2.5; styled svg / unstyled svg <= 1.2 (the same
cases as ``vector_bench.py``'s 14.9 rows). ``--stages`` also prints, for this tree, where the
styled frame's wall time goes (GL queue drained around each stage on the GL thread, so they
add up to more than the frame, which overlaps them; the vector drawing is traced on a thread
of its own beside the frame's submission, timed there undrained).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import threading
import time
from pathlib import Path
from typing import Any

from tree_child import TreeChild, interleaved

ROOT = Path(__file__).resolve().parents[1]
MESH = ROOT.parent / "shared" / "meshes" / "stanford-bunny.obj"
STYLED = {"lines": {"silhouette": {"stroke": {"taper": {"start": 24.0, "end": 24.0},
                                              "thickness_by_depth": {"near": 1.4, "far": 0.5}}}}}
# case -> (request params, what is timed)
CASES: dict[str, tuple[dict[str, Any], str]] = {
    "lambert frame": ({"preset": "lambert", "output": {"antialias": 1}}, "frame"),
    "styled frame": ({**STYLED, "output": {"antialias": 1}}, "frame"),
    "unstyled svg": ({"output": {"format": "svg"}}, "svg"),
    "styled svg": ({**STYLED, "output": {"format": "svg"}}, "svg"),
}
TARGETS = (("14.9 styled frame / lambert frame (<= 2.5)", "styled frame", "lambert frame"),
           ("14.9 styled svg / unstyled svg (<= 1.2)", "styled svg", "unstyled svg"))


def child(size: int) -> None:
    """Serve case names on stdin, one JSON reply ([wall, cpu] seconds) a line."""
    from api_schemas.request import RenderRequest
    from renderer import Renderer

    renderer = Renderer()
    prepared = renderer.load(MESH.read_bytes(), MESH.name)
    print(json.dumps({"ready": renderer.info.renderer}), flush=True)
    for line in sys.stdin:
        params, what = CASES[json.loads(line)]
        request = RenderRequest.model_validate({**params, "output": {**params["output"], "width": size, "height": size}})
        t, c = time.perf_counter(), time.process_time()
        result = renderer.render(prepared, request)
        if what == "svg":
            result.svg()
        print(json.dumps([time.perf_counter() - t, time.process_time() - c]), flush=True)


def stages(size: int, runs: int) -> None:
    """Where this tree's styled frame goes: each stage timed with the GL queue drained."""
    import renderer.engine as engine
    from api_schemas.request import RenderRequest
    from renderer import Renderer
    from renderer.gl.targets import RenderTarget

    renderer = Renderer()
    prepared = renderer.load(MESH.read_bytes(), MESH.name)
    spent: dict[str, float] = {}

    def timed(owner: Any, name: str, label: str) -> None:
        inner = getattr(owner, name)

        def wrapper(*args: Any, **kwargs: Any) -> Any:
            gl = threading.current_thread() is threading.main_thread()  # the tracing thread has no GL
            if gl:
                renderer.ctx.finish()
            start = time.perf_counter()
            out = inner(*args, **kwargs)
            if gl:
                renderer.ctx.finish()
            spent[label] = spent.get(label, 0.0) + time.perf_counter() - start
            return out

        setattr(owner, name, wrapper)

    timed(engine, "plan_frame", "plans")
    timed(engine.Renderer, "_items", "item pass (draw + read)")
    timed(engine.Renderer, "_submit", "frame submitted and rasterised")
    timed(engine, "build_drawing", "vector drawing (visibility, chains, strokes)")
    timed(engine, "draw_strokes", "strokes drawn")
    timed(RenderTarget, "read", "read back")
    request = RenderRequest.model_validate({**STYLED, "output": {"antialias": 1, "width": size, "height": size}})
    renderer.render(prepared, request)
    rows: dict[str, list[float]] = {}
    for _ in range(runs):
        spent.clear()
        renderer.render(prepared, request)
        for k, v in spent.items():
            rows.setdefault(k, []).append(v)
    print("\n| stage of this tree's styled frame (GL drained around each) | ms |\n|---|---:|")
    for label, values in rows.items():
        print(f"| {label} | {1000 * statistics.median(values):.1f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=9)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--baseline", type=Path, help="a second code tree, timed interleaved")
    parser.add_argument("--stages", action="store_true", help="this tree's styled frame by stage")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.size)
        return
    trees = [TreeChild("this tree", ROOT, Path(__file__), ["--size", str(args.size)], {})]
    if args.baseline:
        trees.insert(0, TreeChild("baseline", args.baseline.resolve(), Path(__file__), ["--size", str(args.size)], {}))
    wall, cpu = interleaved(trees, list(CASES), args.rounds)
    labels = [t.label for t in trees]
    print(f"{trees[0].ready['ready']}; bunny {args.size}x{args.size}, median of {args.rounds} rounds (ms)\n")
    print("| case | " + " | ".join(f"{label} wall | {label} CPU" for label in labels) + " |")
    print("|---|" + "---:|---:|" * len(labels))
    for case in CASES:
        print(f"| {case} | " + " | ".join(f"{wall[label, case]:,.1f} | {cpu[label, case]:,.1f}" for label in labels) + " |")
    print("\n| target | " + " | ".join(f"{label} wall | {label} CPU" for label in labels) + " |")
    print("|---|" + "---:|---:|" * len(labels))
    for name, a, b in TARGETS:
        print(f"| {name} | " + " | ".join(
            f"{wall[label, a] / wall[label, b]:.2f}x | {cpu[label, a] / cpu[label, b]:.2f}x" for label in labels) + " |")
    if args.stages:
        stages(args.size, args.rounds)


if __name__ == "__main__":
    main()

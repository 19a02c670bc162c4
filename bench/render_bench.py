"""Renderer benchmark (not a test): medians on the shared meshes at 1024², ratios against
a bare single-pass Lambert render of the same mesh measured in the same run.

    .venv/bin/python bench/render_bench.py [--runs 9] [--size 1024] [--methods]
        [--baseline DIR] [--only TEXT ...]

``--methods --baseline DIR``: the methods table for this tree and the code tree ``DIR``
(e.g. a ``git archive`` of main), each in a process of its own (this script with
``--child``), interleaved frame by frame with each tree's own bare Lambert pass; the
issue's target (17.2: every method <= 2.0x the bare pass at AA 1) is read off each tree's
ratios. ``--only``: the methods whose label contains one of the texts.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.features import compute_features
from renderer.mesh import load_mesh

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"
TARGET = 2.0  # issue 17.2: every method within 2x the bare Lambert pass at AA 1


def median_ms(fn: Callable[[], object], runs: int) -> float:
    fn()  # warm-up: shader caches, first allocation of targets
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return 1000 * statistics.median(times)


def interleaved(fns: dict[str, Callable[[], object]], runs: int) -> tuple[dict[str, float], dict[str, float]]:
    """(wall, cpu): medians in ms of ``fns`` run in turn, so background load hits each alike.
    ``cpu`` is this process's CPU time (every llvmpipe thread included): on a shared box it
    moves far less with other people's load than the wall clock, so its ratios are the
    steadier read of how much rendering work a request costs."""
    for fn in fns.values():
        fn()
    wall: dict[str, list[float]] = {k: [] for k in fns}
    cpu: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(runs):
        for key, fn in fns.items():
            start, start_cpu = time.perf_counter(), time.process_time()
            fn()
            wall[key].append(time.perf_counter() - start)
            cpu[key].append(time.process_time() - start_cpu)
    return ({k: 1000 * statistics.median(v) for k, v in wall.items()},
            {k: 1000 * statistics.median(v) for k, v in cpu.items()})


def interleaved_ms(fns: dict[str, Callable[[], object]], runs: int) -> dict[str, float]:
    """Wall-clock medians of ``fns`` run in turn, so background load hits each alike (ratios hold)."""
    return interleaved(fns, runs)[0]


def request(size: int, **params: Any) -> RenderRequest:
    out = {"width": size, "height": size, "antialias": 1, **params.pop("output", {})}
    return RenderRequest.model_validate({**params, "output": out})


def foundation(renderer: Renderer, runs: int, size: int) -> None:
    print(f"\n## Foundation, {size}x{size}, antialias off, median of {runs} (ms)\n")
    print("| mesh | load | features | cached load | bare lambert | full toon+crease+silhouette | ratio | PNG encode | PNG / render |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in ("stanford-bunny.obj", "fandisk.obj"):
        data = (MESHES / name).read_bytes()
        load = median_ms(lambda: load_mesh(data, name), runs)
        mesh = load_mesh(data, name)
        features = median_ms(lambda: compute_features(mesh), runs)
        prepared = renderer.load(data, name)
        cached = median_ms(lambda: renderer.load(data, name), runs)
        bare_req = request(size, preset="lambert")
        full_req = request(size)  # defaults: toon + creases + object-space silhouettes + boundaries
        result = renderer.render(prepared, full_req)
        t = interleaved_ms({"bare": lambda: renderer.render(prepared, bare_req),
                            "full": lambda: renderer.render(prepared, full_req),
                            "png": lambda: result.png()}, runs)
        bare, full, png = t["bare"], t["full"], t["png"]
        print(f"| {name} | {load:.1f} | {features:.1f} | {cached:.2f} | {bare:.1f} | {full:.1f} | "
              f"{full / bare:.2f}x | {png:.1f} | {png / full:.2f} |")


METHODS: dict[str, dict[str, Any]] = {
    "toon+crease+silhouette (default)": {},
    "wireframe polygon_offset": {"lines": {"wireframe": {"enabled": True, "method": "polygon_offset"}}},
    "wireframe texture": {"lines": {"wireframe": {"enabled": True, "method": "texture"}}},
    "hidden_line preset (dashed)": {"preset": "hidden_line"},
    "hidden faint": {"preset": "hidden_line", "lines": {"hidden": {"mode": "faint"}}},
    "halo preset (show + halo 3 px)": {"preset": "halo"},
    "technical preset": {"preset": "technical"},
    **{f"silhouette {m}": {"lines": {"silhouette": {"method": m}}}
       for m in ("object_space", "texture", "backface_lines", "backface_fill", "image_space")},
    "toon, antialias 2 (MSAA)": {"output": {"antialias": 2}},
    "toon, antialias 4 (MSAA)": {"output": {"antialias": 4}},
    "wireframe polygon_offset, antialias 4 (MSAA)": {
        "lines": {"wireframe": {"enabled": True, "method": "polygon_offset"}}, "output": {"antialias": 4}},
    "silhouette backface_lines, antialias 4 (MSAA)": {
        "lines": {"silhouette": {"method": "backface_lines"}}, "output": {"antialias": 4}},
}


def selected(only: list[str] | None) -> dict[str, dict[str, Any]]:
    return {k: v for k, v in METHODS.items() if not only or any(o in k for o in only)}


def child(size: int) -> None:
    """``--child``: render the bunny's methods on request, one JSON line in ([label, frames])
    and out ([[wall s, cpu s], ...]); ``"bare"`` is the bare Lambert pass."""
    renderer = Renderer()
    prepared = renderer.load((MESHES / "stanford-bunny.obj").read_bytes(), "bunny.obj")
    reqs = {label: request(size, **params) for label, params in METHODS.items()}
    reqs["bare"] = request(size, preset="lambert")
    for req in reqs.values():  # shader caches, targets, per-mesh buffers
        renderer.render(prepared, req)
    print(json.dumps("ready"), flush=True)
    for line in sys.stdin:
        label, frames = json.loads(line)
        out = []
        for _ in range(frames):
            start, start_cpu = time.perf_counter(), time.process_time()
            renderer.render(prepared, reqs[label])
            out.append([time.perf_counter() - start, time.process_time() - start_cpu])
        print(json.dumps(out), flush=True)


def methods_against(baseline: Path, runs: int, size: int, only: list[str] | None) -> None:
    """The methods table of this tree and ``baseline``, interleaved frame by frame."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from tree_child import TreeChild

    here = Path(__file__).resolve().parents[1]
    trees = [TreeChild(label, root, Path(__file__), ["--size", str(size)], {})
             for label, root in (("baseline", baseline.resolve()), ("this tree", here))]
    print(f"\n## Methods on the bunny, {size}x{size}, AA 1, median of {runs} frames, each tree "
          "interleaved frame by frame with its own bare lambert pass\n")
    print("| method | baseline ms | baseline ratio | baseline CPU ratio | this tree ms | this tree ratio "
          f"| this tree CPU ratio | <= {TARGET}x? |")
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for label in selected(only):
        times: dict[tuple[str, str], list[list[float]]] = {}
        for _ in range(runs):
            for tree in trees:
                for case in ("bare", label):
                    times.setdefault((tree.label, case), []).extend(tree.ask([case, 1]))
        cells = []
        for tree in trees:
            wall = {c: statistics.median(t[0] for t in times[(tree.label, c)]) for c in ("bare", label)}
            cpu = {c: statistics.median(t[1] for t in times[(tree.label, c)]) for c in ("bare", label)}
            cells.append((1000 * wall[label], wall[label] / wall["bare"], cpu[label] / cpu["bare"]))
        (bm, br, bc), (nm, nr, nc) = cells
        verdict = "yes" if max(nr, nc) <= TARGET else "wall" if nr <= TARGET else "CPU" if nc <= TARGET else "no"
        if "antialias" in label:
            verdict = "(AA 1 target)"
        print(f"| {label} | {bm:.1f} | {br:.2f}x | {bc:.2f}x | {nm:.1f} | **{nr:.2f}x** | **{nc:.2f}x** | {verdict} |",
              flush=True)
    for tree in trees:
        tree.close()


def methods(renderer: Renderer, runs: int, size: int) -> None:
    data = (MESHES / "stanford-bunny.obj").read_bytes()
    prepared = renderer.load(data, "bunny.obj")
    bare_req = request(size, preset="lambert")
    print(f"\n## Methods on the bunny, {size}x{size}, median of {runs}, each interleaved with "
          "the bare lambert pass\n")
    print("| method | ms | bare lambert ms | ratio to bare | CPU ms | bare CPU ms | CPU ratio |")
    print("|---|---|---|---|---|---|---|")
    for label, params in METHODS.items():
        req = request(size, **params)
        t, c = interleaved({"bare": lambda: renderer.render(prepared, bare_req),
                            "method": lambda: renderer.render(prepared, req)}, runs)
        print(f"| {label} | {t['method']:.1f} | {t['bare']:.1f} | {t['method'] / t['bare']:.2f}x | "
              f"{c['method']:.1f} | {c['bare']:.1f} | {c['method'] / c['bare']:.2f}x |")
    fandisk = renderer.load((MESHES / "fandisk.obj").read_bytes(), "fandisk.obj")
    bare_f = median_ms(lambda: renderer.render(fandisk, request(size, preset="lambert")), runs)
    stencil = request(size, lines={"wireframe": {"enabled": True, "method": "stencil"}})
    st = median_ms(lambda: renderer.render(fandisk, stencil), max(3, runs // 3))
    print(f"| wireframe stencil (fandisk, 12,946 faces; bunny is over the cap) | {st:.1f} | "
          f"{st / bare_f:.2f}x of fandisk's bare {bare_f:.1f} ms |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--methods", action="store_true", help="also time every line method")
    parser.add_argument("--baseline", type=Path, help="with --methods: compare against this code tree")
    parser.add_argument("--only", nargs="+", help="with --baseline: the methods whose label has one of these")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.size)
        return
    if args.methods and args.baseline is not None:
        methods_against(args.baseline, args.runs, args.size, args.only)
        return
    renderer = Renderer()
    print(f"GL renderer: {renderer.info.renderer}")
    foundation(renderer, args.runs, args.size)
    if args.methods:
        methods(renderer, args.runs, args.size)


if __name__ == "__main__":
    main()

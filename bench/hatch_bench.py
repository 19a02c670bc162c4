"""Hatching and pen order: the speed table of issue 15.

    .venv/bin/python bench/hatch_bench.py [--size 1024] [--repeat 7] [--baseline DIR] [--no-png]

Markdown tables, medians of ``--repeat`` runs, every row timed *interleaved* with its
baseline (background load on the shared box hits both alike: read the ratios):

- PNG: ``Renderer.render(...).image`` with the toon fill (the bare pass) and with the hatch
  fill in screen and object space (toon, hatch screen, hatch object, toon, ...); the ratio
  hatch / toon per run, its median.
- SVG of the bunny end to end (``Renderer.render(...).svg()``, ``svg_fill = vector``),
  interleaved with the same SVG without hatching (``svg_fill = none``: the line drawing
  alone); with ``--baseline DIR`` also the hatched SVG of another code tree (a child process,
  ``PYTHONPATH=DIR``, asked in turn: e.g. ``git archive <commit> | tar -x -C DIR``).
- Where the hatched SVG's time goes: the engine's steps timed in place (wall): the item
  buffer (``Renderer._items``), the band image's draw (``_submit``: submitted and flushed,
  llvmpipe rasterises it while the lines are traced), line visibility and chaining
  (``build_drawing``), what is left of the wait for the band image (``RenderTarget.read``),
  cutting it along the contours, tracing the bands, clipping the hatch lines, writing the
  SVG. The line steps (item buffer, visibility, chaining) are issue-vector's.
- Pen order: ``renderer.vector.pen_order.optimize`` on 5,000 random short segments and on
  the hatched bunny's layer; wall and process CPU, travel before and after. With
  ``--baseline DIR`` that tree's ``renderer/vector/pen_order.py`` (loaded by path) in turn.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MESHES = ROOT.parent / "shared" / "meshes"
sys.path.append(str(ROOT / "tests"))  # meshgen; last, so tests/renderer shadows nothing

NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}


def request(size: int, **params: Any) -> Any:
    from api_schemas.request import RenderRequest

    out = {"width": size, "height": size, **params.pop("output", {})}
    return RenderRequest.model_validate({"output": out, **params})


def hatched_svg(size: int, fill: str = "vector") -> Any:
    return request(size, fill={"mode": "hatch"}, output={"format": "svg", "svg_fill": fill})


def interleaved(fns: dict[str, Callable[[], float | None]], repeat: int) -> dict[str, list[float]]:
    """ms per call of each of ``fns``, in turn; a function that returns a number reports
    its own time (seconds: a child process timing itself)."""
    for fn in fns.values():
        fn()  # warm: caches, targets, the shaders' first use in llvmpipe
    times: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(repeat):
        for name, fn in fns.items():
            t = time.perf_counter()
            own = fn()
            times[name].append(1000 * (own if own is not None else time.perf_counter() - t))
    return times


def untimed(fn: Callable[[], object]) -> Callable[[], None]:
    """``fn`` for :func:`interleaved`, timed from outside."""
    def call() -> None:
        fn()
    return call


def med(values: list[float]) -> float:
    return statistics.median(values)


def child() -> None:
    """The baseline tree: one hatched SVG of the bunny per line on stdin, its seconds out."""
    from renderer import Renderer

    r = Renderer()
    bunny = r.load((MESHES / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    q = hatched_svg(int(os.environ["HATCH_SIZE"]))
    print(json.dumps({"ready": True}), flush=True)
    for _ in sys.stdin:
        t = time.perf_counter()
        r.render(bunny, q).svg()
        print(json.dumps(time.perf_counter() - t), flush=True)


class Baseline:
    def __init__(self, tree: Path, size: int) -> None:
        env = {**os.environ, "PYTHONPATH": str(tree), "HATCH_SIZE": str(size)}
        self.proc = subprocess.Popen([sys.executable, __file__, "--child"], env=env, text=True,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        self.ask_line()

    def ask_line(self) -> Any:
        assert self.proc.stdout is not None
        return json.loads(self.proc.stdout.readline())

    def svg(self) -> float:
        assert self.proc.stdin is not None
        self.proc.stdin.write("svg\n")
        self.proc.stdin.flush()
        seconds: float = self.ask_line()
        return seconds

    def close(self) -> None:
        assert self.proc.stdin is not None
        self.proc.stdin.close()
        self.proc.wait()


def png_table(r: Any, size: int, repeat: int) -> None:
    from meshgen import uv_sphere_obj

    print(f"\n### PNG {size}², lines off, medians of {repeat} interleaved runs (ms)\n")
    print("| mesh | toon | hatch screen | hatch object | screen / toon | object / toon |")
    print("|---|---:|---:|---:|---:|---:|")
    for name in ("sphere", "stanford-bunny", "fandisk", "spot"):
        data = uv_sphere_obj(96, 192) if name == "sphere" else (MESHES / f"{name}.obj").read_bytes()
        prepared = r.load(data, "sphere.obj" if name == "sphere" else f"{name}.obj")
        reqs = {
            "toon": request(size, lines=NO_LINES),
            "screen": request(size, lines=NO_LINES, fill={"mode": "hatch"}),
            "object": request(size, lines=NO_LINES, fill={"mode": "hatch", "space": "object"}),
        }
        t = interleaved({k: untimed(lambda q=q: r.render(prepared, q).image) for k, q in reqs.items()}, repeat)
        ratio = {k: med(list(np.array(t[k]) / np.array(t["toon"]))) for k in ("screen", "object")}
        print(f"| {name} | {med(t['toon']):.1f} | {med(t['screen']):.1f} | {med(t['object']):.1f} | "
              f"{ratio['screen']:.2f}x | {ratio['object']:.2f}x |")


def svg_table(r: Any, bunny: Any, size: int, repeat: int, baseline: Baseline | None) -> None:
    hatched, plain = hatched_svg(size), hatched_svg(size, "none")
    fns: dict[str, Callable[[], float | None]] = {
        "hatched": untimed(lambda: r.render(bunny, hatched).svg()),
        "lines only": untimed(lambda: r.render(bunny, plain).svg()),
    }
    if baseline is not None:
        fns["baseline hatched"] = baseline.svg
    t = interleaved(fns, repeat)
    paths = r.render(bunny, hatched).svg().count(b"<path")
    print(f"\n### SVG of the bunny {size}², end to end, medians of {repeat} interleaved runs (ms)\n")
    print("| " + " | ".join(t) + " | hatched / lines only |" + (" hatched / baseline |" if baseline else ""))
    print("|" + "---:|" * (len(t) + 1 + (baseline is not None)))
    ratio = med(list(np.array(t["hatched"]) / np.array(t["lines only"])))
    row = " | ".join(f"{med(v):.1f}" for v in t.values())
    extra = f" {med(list(np.array(t['hatched']) / np.array(t['baseline hatched']))):.2f}x |" if baseline else ""
    print(f"| {row} | {ratio:.2f}x |{extra}")
    print(f"\n{paths} paths in the hatched SVG.")


def stage_table(r: Any, bunny: Any, size: int, repeat: int) -> None:
    """The hatched SVG's steps, timed where the engine calls them (wall, ms)."""
    from renderer import engine
    from renderer.gl.targets import RenderTarget

    spent: dict[str, list[float]] = {}
    names = {"_items": "item buffer (GPU pass + read-back)",
             "_submit": "band image drawn (submitted; rasterised meanwhile)",
             "build_drawing": "line visibility + chaining (CPU)",
             "read": "band image read-back (what is left of its wait)",
             "cut_along": "band image cut along the contours",
             "band_boundaries": "bands traced (marching squares)",
             "hatch_lines": "hatch lines clipped (scanline)"}
    saved: dict[str, Any] = {}

    def timed(owner: Any, attr: str) -> None:
        fn = getattr(owner, attr)
        saved[attr] = (owner, fn)

        def wrapper(*a: Any, **k: Any) -> Any:
            t = time.perf_counter()
            out = fn(*a, **k)
            spent.setdefault(names[attr], []).append(1000 * (time.perf_counter() - t))
            return out

        setattr(owner, attr, wrapper)

    for attr in ("_items", "_submit"):
        timed(engine.Renderer, attr)
    timed(RenderTarget, "read")
    for attr in ("build_drawing", "cut_along", "band_boundaries", "hatch_lines"):
        timed(engine, attr)
    q = hatched_svg(size)
    totals, writes, rest = [], [], []
    try:
        for i in range(repeat + 1):
            t = time.perf_counter()
            result = r.render(bunny, q)
            t1 = time.perf_counter()
            result.svg()
            t2 = time.perf_counter()
            if i == 0:  # warm-up
                spent.clear()
                continue
            totals.append(1000 * (t2 - t))
            writes.append(1000 * (t2 - t1))
            rest.append(totals[-1] - writes[-1] - sum(v[-1] for v in spent.values()))  # this run's
    finally:
        for attr, (owner, fn) in saved.items():
            setattr(owner, attr, fn)
    spent["SVG written"] = writes
    total = med(totals)
    print(f"\n### Where the hatched SVG of the bunny's time goes ({size}², medians of {repeat}, wall ms)\n")
    print("| step | ms | share |")
    print("|---|---:|---:|")
    for name, v in spent.items():
        print(f"| {name} | {med(v):.1f} | {100 * med(v) / total:.0f} % |")
    print(f"| the rest (plans, contour segments, layers, page) | {med(rest):.1f} | {100 * med(rest) / total:.0f} % |")
    print(f"| **end to end** | **{total:.1f}** | 100 % |")


def pen_module(tree: Path) -> ModuleType:
    spec = importlib.util.spec_from_file_location("baseline_pen_order", tree / "renderer/vector/pen_order.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def pen_table(r: Any, bunny: Any, size: int, repeat: int, baseline: Path | None) -> None:
    from renderer.plan import MERGE_TOLERANCE, PEN_SIMPLIFY
    from renderer.vector import pen_order
    from renderer.vector.polylines import Polylines

    rng = np.random.default_rng(0)
    n = 5000
    a = rng.uniform(0, size, (n, 2))
    b = a + rng.normal(0, 8, (n, 2))
    pts = np.zeros((2 * n, 3))
    pts[0::2, :2], pts[1::2, :2] = a, b
    segments = Polylines(pts, np.arange(0, 2 * n + 1, 2, dtype=np.int64), np.zeros(n, bool))
    drawing = r.render(bunny, hatched_svg(size)).drawing
    hatch = next(layer.lines for layer in drawing.layers if layer.name == "hatch")
    trees = {"this tree": pen_order} | ({"baseline": pen_module(baseline)} if baseline else {})
    print(f"\n### Pen order ({size}²), medians of {repeat} interleaved runs\n")
    print("| paths | tree | ms wall | ms CPU | travel px before | after | paths after |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for label, lines in ((f"{n} random segments", segments), (f"bunny hatch layer ({len(hatch)})", hatch)):
        wall: dict[str, list[float]] = {k: [] for k in trees}
        cpu: dict[str, list[float]] = {k: [] for k in trees}
        done: dict[str, Any] = {}
        for i in range(repeat + 1):
            for name, module in trees.items():
                t, c = time.perf_counter(), time.process_time()
                done[name] = module.optimize(lines, merge=MERGE_TOLERANCE, tolerance=PEN_SIMPLIFY)
                if i:  # the first round warms
                    wall[name].append(1000 * (time.perf_counter() - t))
                    cpu[name].append(1000 * (time.process_time() - c))
        for name in trees:
            print(f"| {label} | {name} | {med(wall[name]):.1f} | {med(cpu[name]):.1f} | "
                  f"{pen_order.travel(lines):.0f} | {pen_order.travel(done[name]):.0f} | {len(done[name])} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--baseline", type=Path, default=None, help="another code tree to interleave with")
    parser.add_argument("--no-png", action="store_true", help="skip the PNG table")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child()
        return
    from renderer import Renderer

    r = Renderer()
    print(f"GL: {r.info.renderer}")
    if not args.no_png:
        png_table(r, args.size, args.repeat)
    bunny = r.load((MESHES / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    baseline = Baseline(args.baseline, args.size) if args.baseline else None
    try:
        svg_table(r, bunny, args.size, args.repeat, baseline)
    finally:
        if baseline is not None:
            baseline.close()
    stage_table(r, bunny, args.size, args.repeat)
    pen_table(r, bunny, args.size, args.repeat, args.baseline)
    r.close()


if __name__ == "__main__":
    main()

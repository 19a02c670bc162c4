"""Hatching and pen order: the speed table of issue 15.

    .venv/bin/python bench/hatch_bench.py [--size 1024] [--repeat 9]

Rows (medians of ``--repeat`` runs; the mesh loaded and on the GPU first, one warm-up):

- PNG: ``Renderer.render(...).image`` with the toon fill (the bare pass) and with the hatch
  fill in screen and object space, *interleaved* (toon, hatch screen, hatch object, toon, ...)
  so drift on a shared machine hits all alike; the ratio hatch / toon per run, its median.
- SVG: ``Renderer.render(...).svg()`` end to end of the hatched bunny (``svg_fill = vector``),
  interleaved with the same SVG without hatching (``svg_fill = none``); its path count.
- Pen order: ``renderer.vector.pen_order.optimize`` on 5,000 random short segments and on the
  hatched bunny's layers.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.plan import MERGE_TOLERANCE, PEN_SIMPLIFY
from renderer.vector.pen_order import optimize, travel
from renderer.vector.polylines import Polylines

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}


def request(size: int, **params: Any) -> RenderRequest:
    out = {"width": size, "height": size, **params.pop("output", {})}
    return RenderRequest.model_validate({"output": out, **params})


def interleaved(fns: dict[str, Any], repeat: int) -> dict[str, list[float]]:
    for fn in fns.values():
        fn()  # warm: caches, targets, the shaders' first use in llvmpipe
    times: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(repeat):
        for name, fn in fns.items():
            t = time.perf_counter()
            fn()
            times[name].append(1000 * (time.perf_counter() - t))
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--repeat", type=int, default=9)
    args = parser.parse_args()
    from meshgen import uv_sphere_obj

    r = Renderer()
    size, repeat = args.size, args.repeat
    print(f"PNG {size}x{size}, lines off, medians of {repeat} interleaved runs (ms)")
    print(f"{'mesh':16s} {'toon':>8s} {'hatch scr':>9s} {'hatch obj':>9s} {'scr/toon':>8s} {'obj/toon':>8s}")
    for name in ("sphere", "stanford-bunny", "fandisk", "spot"):
        data = uv_sphere_obj(96, 192) if name == "sphere" else (MESHES / f"{name}.obj").read_bytes()
        prepared = r.load(data, "sphere.obj" if name == "sphere" else f"{name}.obj")
        reqs = {
            "toon": request(size, lines=NO_LINES),
            "screen": request(size, lines=NO_LINES, fill={"mode": "hatch"}),
            "object": request(size, lines=NO_LINES, fill={"mode": "hatch", "space": "object"}),
        }
        t = interleaved({k: (lambda q=q: r.render(prepared, q).image) for k, q in reqs.items()}, repeat)
        ratio = {k: statistics.median(np.array(t[k]) / np.array(t["toon"])) for k in ("screen", "object")}
        print(f"{name:16s} {statistics.median(t['toon']):8.1f} {statistics.median(t['screen']):9.1f} "
              f"{statistics.median(t['object']):9.1f} {ratio['screen']:8.2f} {ratio['object']:8.2f}")

    bunny = r.load((MESHES / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    hatched = request(size, fill={"mode": "hatch"}, output={"format": "svg", "svg_fill": "vector"})
    plain = request(size, fill={"mode": "hatch"}, output={"format": "svg", "svg_fill": "none"})
    t = interleaved({"hatched": lambda: r.render(bunny, hatched).svg(),
                     "plain": lambda: r.render(bunny, plain).svg()}, repeat)
    svg = r.render(bunny, hatched).svg()
    print(f"\nSVG of the bunny {size}x{size}, end to end (ms): hatched {statistics.median(t['hatched']):.1f}, "
          f"lines only {statistics.median(t['plain']):.1f}; {svg.count(b'<path')} paths")

    rng = np.random.default_rng(0)
    n = 5000
    a = rng.uniform(0, size, (n, 2))
    b = a + rng.normal(0, 8, (n, 2))
    pts = np.zeros((2 * n, 3))
    pts[0::2, :2], pts[1::2, :2] = a, b
    segments = Polylines(pts, np.arange(0, 2 * n + 1, 2, dtype=np.int64), np.zeros(n, bool))
    drawing = r.render(bunny, hatched).drawing
    assert drawing is not None
    hatch = next(layer.lines for layer in drawing.layers if layer.name == "hatch")
    print("\nPen order (ms wall / ms CPU of this process, travel in px before -> after)")
    for label, lines in ((f"{n} random segments", segments), (f"bunny hatch layer ({len(hatch)} paths)", hatch)):
        t = interleaved({"opt": lambda lines=lines: optimize(lines, merge=MERGE_TOLERANCE, tolerance=PEN_SIMPLIFY)},
                        repeat)
        cpu = []
        for _ in range(repeat):  # CPU time: what the step costs when the machine is shared
            c = time.process_time()
            done = optimize(lines, merge=MERGE_TOLERANCE, tolerance=PEN_SIMPLIFY)
            cpu.append(1000 * (time.process_time() - c))
        print(f"{label:34s} {statistics.median(t['opt']):7.1f} / {statistics.median(cpu):6.1f}   "
              f"{travel(lines):10.0f} -> {travel(done):8.0f} ({len(done)} paths)")
    r.close()


if __name__ == "__main__":
    main()

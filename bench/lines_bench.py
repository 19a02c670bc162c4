"""Line types beyond the lecture (not a test): the bunny at 1024², medians of ``--runs``, each
row interleaved with the bare Lambert pass (ratios hold under background load).

    .venv/bin/python bench/lines_bench.py [--runs 9] [--size 1024]

Targets (issue 14): smooth contours ≤ 1.6× bare (PNG); intersection lines, once cached, add
≤ 5 % to a render; a stroke-styled PNG ≤ 2.5× bare; a stroke-styled SVG ≤ 1.2× the unstyled.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import Any

from render_bench import MESHES, interleaved_ms, request

from renderer import Renderer
from renderer.prepared import PreparedMesh

ROWS: dict[str, dict[str, Any]] = {
    "toon + object-space silhouette (default)": {},
    "toon + smooth silhouette": {"lines": {"silhouette": {"method": "smooth"}}},
    "toon + light contour": {"lines": {"light_contour": {"enabled": True}}},
    "toon + intersection (cached)": {"lines": {"intersection": {"enabled": True}}},
    "toon + styled silhouette (taper, depth)": {"lines": {"silhouette": {"stroke": {
        "taper": {"start": 24.0, "end": 24.0}, "thickness_by_depth": {"near": 1.4, "far": 0.5}}}}},
    "ink preset": {"preset": "ink"},
    "sketch preset": {"preset": "sketch"},
    "halo preset, object space": {"preset": "halo"},
    "halo preset, smooth": {"preset": "halo", "lines": {"silhouette": {"method": "smooth"}}},
}
SVG_ROWS: dict[str, dict[str, Any]] = {
    "SVG, object-space silhouette": {"output": {"format": "svg"}},
    "SVG, smooth silhouette": {"output": {"format": "svg"}, "lines": {"silhouette": {"method": "smooth"}}},
    "SVG, styled silhouette (taper, depth)": {"output": {"format": "svg"}, "lines": {"silhouette": {"stroke": {
        "taper": {"start": 24.0, "end": 24.0}, "thickness_by_depth": {"near": 1.4, "far": 0.5}}}}},
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--size", type=int, default=1024)
    args = parser.parse_args()
    renderer = Renderer()
    data = (MESHES / "stanford-bunny.obj").read_bytes()
    prepared = renderer.load(data, "bunny.obj")
    bare = request(args.size, preset="lambert")
    print(f"GL renderer: {renderer.info.renderer}\n")
    print(f"## Bunny, {args.size}x{args.size}, antialias off, median of {args.runs} (ms)\n")
    print("| request | ms | bare lambert ms | ratio to bare |")
    print("|---|---|---|---|")
    for label, params in {**ROWS, **SVG_ROWS}.items():
        req = request(args.size, **params)
        # the drawing only (SVG rows: written too, it is made lazily); no PNG encode
        row = (lambda r=req: renderer.render(prepared, r).svg()) if label in SVG_ROWS else (
            lambda r=req: renderer.render(prepared, r))
        t = interleaved_ms({"bare": lambda: renderer.render(prepared, bare), "row": row}, args.runs)
        print(f"| {label} | {t['row']:.1f} | {t['bare']:.1f} | {t['row'] / t['bare']:.2f}x |")
    plain = request(args.size)
    crossing = request(args.size, **ROWS["toon + intersection (cached)"])
    t = interleaved_ms({"plain": lambda: renderer.render(prepared, plain),
                        "crossing": lambda: renderer.render(prepared, crossing)}, args.runs)
    print(f"\nIntersection lines once cached add {100 * (t['crossing'] / t['plain'] - 1):+.1f} % "
          f"({t['crossing']:.1f} vs {t['plain']:.1f} ms).")
    fresh = PreparedMesh.build(prepared.mesh)
    start = time.perf_counter()
    _ = fresh.intersections
    print(f"Their once-per-mesh pass on the bunny: {1000 * (time.perf_counter() - start):.0f} ms "
          "(bench/intersection_bench.py: 1M faces).")
    svg = {k: request(args.size, **p) for k, p in SVG_ROWS.items()}
    def writer(r: Any) -> Callable[[], bytes]:
        return lambda: renderer.render(prepared, r).svg()

    t = interleaved_ms({k: writer(r) for k, r in svg.items()}, args.runs)
    a, b, c = t.values()
    print(f"Smooth SVG / object-space SVG: {b / a:.2f}x; styled SVG / unstyled SVG: {c / a:.2f}x.")


if __name__ == "__main__":
    main()

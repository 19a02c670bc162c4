"""The vector path's targets (issue 17 items 1 and 5, issue 14 item 9) in one table, this
tree against a baseline tree, interleaved.

    .venv/bin/python bench/vector_bench.py [--baseline DIR] [--rounds 5] [--size 1024]
        [--cache /tmp/inkmesh-growth] [--only WORD ...]

Each code tree runs in its own process (this script with ``--child``, ``PYTHONPATH`` = the
tree, as ``mesh_growth.py`` does); every case is warmed once per tree (mesh loaded, on the
GPU, anything computed lazily made), then the rounds interleave trees and cases so
background load hits each alike. Medians in ms, wall clock and this process's CPU time
(llvmpipe's rasteriser threads and the vector path's second thread included: the steadier
read on a loaded box); the ratios are the targets. ``--only WORD ...`` keeps the cases whose
name holds one of the words (e.g. ``--only stanford-bunny fandisk``: the 17.1 rows):

  svg / png           SVG of a preset (``.svg()``) over the PNG of the same request
                      (``.png()``): bunny and fandisk, hidden_line and technical (17.1: <= 1.0)
  82k / bunny         the hidden_line SVG of the 82k-face noisy icosphere (``mesh_growth.py``'s
                      level 6) over the bunny's (17.5: <= 3)
  1.3M                the hidden_line SVG of the 1.3M-face one (level 8; 17.5: <= 1.5 s)
  styled / bare       a stroke-styled toon frame over the bare Lambert frame, no encode
                      (14.9: <= 2.5, ``lines_bench.py``'s row)
  styled / unstyled   the stroke-styled SVG over the unstyled SVG (14.9: <= 1.2)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from tree_child import TreeChild, interleaved

ROOT = Path(__file__).resolve().parents[1]
MESHES = ROOT.parent / "shared" / "meshes"
STYLED = {"lines": {"silhouette": {"stroke": {"taper": {"start": 24.0, "end": 24.0},
                                              "thickness_by_depth": {"near": 1.4, "far": 0.5}}}}}
# case -> (mesh, request params, what is timed)
CASES: dict[str, tuple[str, dict[str, Any], str]] = {
    **{f"{m} {p} {fmt}": (m, {"preset": p, "output": {"format": fmt}}, fmt)
       for m in ("stanford-bunny", "fandisk") for p in ("hidden_line", "technical") for fmt in ("svg", "png")},
    "icosphere6 hidden_line svg": ("icosphere6", {"preset": "hidden_line", "output": {"format": "svg"}}, "svg"),
    "icosphere8 hidden_line svg": ("icosphere8", {"preset": "hidden_line", "output": {"format": "svg"}}, "svg"),
    "bunny lambert frame": ("stanford-bunny", {"preset": "lambert", "output": {"antialias": 1}}, "frame"),
    "bunny styled frame": ("stanford-bunny", {**STYLED, "output": {"antialias": 1}}, "frame"),
    "bunny unstyled svg": ("stanford-bunny", {"output": {"format": "svg"}}, "svg"),
    "bunny styled svg": ("stanford-bunny", {**STYLED, "output": {"format": "svg"}}, "svg"),
}


def mesh_path(name: str, cache: Path) -> Path:
    if name.startswith("icosphere"):
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from mesh_growth import noisy_sphere

        return noisy_sphere(int(name.removeprefix("icosphere")), cache)
    return MESHES / f"{name}.obj"


def child(size: int, cache: Path) -> None:
    """Serve case names on stdin, one JSON reply (seconds) a line."""
    from api_schemas.request import RenderRequest
    from renderer import Renderer

    renderer = Renderer(max_faces=20_000_000, max_bytes=2**31)
    prepared: dict[str, Any] = {}
    print(json.dumps({"ready": renderer.info.renderer}), flush=True)
    for line in sys.stdin:
        mesh, params, what = CASES[json.loads(line)]
        if mesh not in prepared:
            path = mesh_path(mesh, cache)
            prepared[mesh] = renderer.load(path.read_bytes(), path.name)
        request = RenderRequest.model_validate({**params, "output": {**params["output"], "width": size, "height": size}})
        t, cpu = time.perf_counter(), time.process_time()
        result = renderer.render(prepared[mesh], request)
        if what == "svg":
            result.svg()
        elif what == "png":
            result.png()
        print(json.dumps([time.perf_counter() - t, time.process_time() - cpu]), flush=True)


def open_tree(label: str, root: Path, size: int, cache: Path) -> TreeChild:
    """One code tree's child process (:func:`child`)."""
    return TreeChild(label, root, Path(__file__), ["--size", str(size), "--cache", str(cache)], {})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--baseline", type=Path, help="a second code tree, timed interleaved")
    parser.add_argument("--cache", type=Path, default=Path("/tmp/inkmesh-growth"))
    parser.add_argument("--only", nargs="+", default=[], help="keep the cases whose name holds one of these")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.size, args.cache)
        return
    cases = [c for c in CASES if not args.only or any(word in c for word in args.only)]
    for name in {CASES[c][0] for c in cases}:
        mesh_path(name, args.cache)  # made once, outside the timed children
    trees = [open_tree("this tree", ROOT, args.size, args.cache)]
    if args.baseline:
        trees.insert(0, open_tree("baseline", args.baseline.resolve(), args.size, args.cache))
    med, cpu = interleaved(trees, cases, args.rounds)
    labels = [t.label for t in trees]
    print(f"{trees[0].ready['ready']}; {args.size}x{args.size}, median of {args.rounds} rounds (ms)\n")
    print("| case | " + " | ".join(f"{label} | {label} CPU" for label in labels) + " |")
    print("|---|" + "---:|---:|" * len(labels))
    for case in cases:
        print(f"| {case} | " + " | ".join(f"{med[label, case]:,.1f} | {cpu[label, case]:,.1f}" for label in labels)
              + " |")

    def ratio(a: str, b: str) -> str:
        return " | ".join(f"{med[label, a] / med[label, b]:.2f}x | {cpu[label, a] / cpu[label, b]:.2f}x"
                          for label in labels)

    rows = [(f"17.1 {m} {p} svg / png (<= 1.0)", f"{m} {p} svg", f"{m} {p} png")
            for m in ("stanford-bunny", "fandisk") for p in ("hidden_line", "technical")]
    rows += [("17.5 82k / bunny hidden_line svg (<= 3)", "icosphere6 hidden_line svg", "stanford-bunny hidden_line svg"),
             ("14.9 styled frame / bare lambert (<= 2.5)", "bunny styled frame", "bunny lambert frame"),
             ("14.9 styled svg / unstyled svg (<= 1.2)", "bunny styled svg", "bunny unstyled svg")]
    print("\n| target | " + " | ".join(f"{label} | {label} CPU" for label in labels) + " |")
    print("|---|" + "---:|---:|" * len(labels))
    for name, a, b in rows:
        if a in cases and b in cases:
            print(f"| {name} | {ratio(a, b)} |")
    if "icosphere8 hidden_line svg" in cases:
        print("| 17.5 1.3M hidden_line svg (<= 1,500 ms) | " + " | ".join(
            f"{med[label, 'icosphere8 hidden_line svg']:,.0f} ms | {cpu[label, 'icosphere8 hidden_line svg']:,.0f} ms"
            for label in labels) + " |")


if __name__ == "__main__":
    main()

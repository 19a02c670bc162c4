"""Cost growth with mesh size (issue 17, item 5): first load, toon PNG, hidden_line SVG.

    .venv/bin/python bench/mesh_growth.py [--levels 5 6 7 8 9] [--rounds 3] [--size 1024]
        [--baseline DIR] [--cache /tmp/inkmesh-growth] [--child-env NAME=VALUE ...]

The meshes are icospheres (subdivision 5..9: 20,480 .. 5,242,880 faces) whose vertices move
radially at random by up to 15 % of the mean edge length (scan-like noise, as the smoothing
oracle's), written once as binary PLY under ``--cache``.

Each code tree runs in its own process (this script with ``--child``, ``PYTHONPATH`` = the
tree); ``--baseline DIR`` adds a second tree (e.g. ``git worktree add /tmp/base main``), and
the rounds interleave trees and meshes so background load hits each alike. Per round and
mesh: the cached mesh is forgotten, then

  first load   ``Renderer.load`` of the bytes (parse + validate + merge + features)
  load CPU     the process CPU time of that load: what a busy box inflates least
  first toon   the first toon PNG after the load (GPU upload, anything computed lazily)
  toon PNG     the toon preset again, ``.png()`` included (default antialias 4)
  hidden SVG   the hidden_line preset as SVG

Medians over the rounds, in ms. The box is shared: read the growth and the ratios.

``--child-env NAME=VALUE`` sets an environment variable in every tree's process alike (e.g.
``NUMPY_MADVISE_HUGEPAGE=0``: see bench/README.md on fresh memory on this VM).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from tree_child import TreeChild

ROOT = Path(__file__).resolve().parents[1]
NOISE = 0.15  # × the mean edge length, radial, uniform in [-NOISE, NOISE]
COLUMNS = ("first load", "load CPU", "first toon", "toon PNG", "hidden SVG")


def noisy_sphere(level: int, cache: Path) -> Path:
    """The binary PLY of icosphere ``level`` with scan-like noise, made once under ``cache``."""
    path = cache / f"icosphere{level}-noise{int(NOISE * 100)}.ply"
    if path.exists():
        return path
    import trimesh

    mesh = trimesh.creation.icosphere(subdivisions=level)
    rng = np.random.default_rng(7)
    e = mesh.edges_unique
    step = NOISE * float(np.linalg.norm(mesh.vertices[e[:, 0]] - mesh.vertices[e[:, 1]], axis=1).mean())
    mesh.vertices *= (1 + step * rng.uniform(-1, 1, len(mesh.vertices)))[:, None]
    cache.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_bytes(mesh.export(file_type="ply"))
    tmp.rename(path)
    return path


def child() -> None:
    """Serve timing requests on stdin (one JSON path a line), one JSON reply a line."""
    from api_schemas.request import RenderRequest
    from renderer import Renderer
    from renderer.mesh import content_hash

    size = int(os.environ["GROWTH_SIZE"])
    renderer = Renderer(max_faces=20_000_000, max_bytes=2**31, cache_size=2)
    out = {"width": size, "height": size}
    toon = RenderRequest.model_validate({"preset": "toon", "output": out})
    svg = RenderRequest.model_validate({"preset": "hidden_line", "output": {**out, "format": "svg"}})
    print(json.dumps({"ready": renderer.info.renderer}), flush=True)
    for line in sys.stdin:
        path = Path(json.loads(line))
        data = path.read_bytes()
        renderer.forget(content_hash(data, "ply"))
        times: dict[str, Any] = {}
        t, cpu = time.perf_counter(), time.process_time()
        prepared = renderer.load(data, path.name)
        times["first load"] = time.perf_counter() - t
        times["load CPU"] = time.process_time() - cpu
        calls = {"first toon": (toon, "png"), "toon PNG": (toon, "png"), "hidden SVG": (svg, "svg")}
        for key, (req, fmt) in calls.items():
            t = time.perf_counter()
            result = renderer.render(prepared, req)
            result.png() if fmt == "png" else result.svg()
            times[key] = time.perf_counter() - t
        times["faces"] = len(prepared.mesh.faces)
        renderer.forget(prepared.mesh.content_hash)
        print(json.dumps(times), flush=True)


def open_tree(label: str, root: Path, size: int, extra_env: dict[str, str]) -> TreeChild:
    """One code tree's child process (:func:`child`)."""
    return TreeChild(label, root, Path(__file__), [], {**extra_env, "GROWTH_SIZE": str(size)})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--levels", type=int, nargs="+", default=[5, 6, 7, 8, 9])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--baseline", type=Path, help="a second code tree, timed interleaved")
    parser.add_argument("--cache", type=Path, default=Path("/tmp/inkmesh-growth"))
    parser.add_argument("--child-env", action="append", default=[], metavar="NAME=VALUE",
                        help="an environment variable for every tree's process")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child()
        return
    meshes = {level: noisy_sphere(level, args.cache) for level in args.levels}
    extra_env = dict(item.split("=", 1) for item in args.child_env)
    trees = [open_tree("this tree", ROOT, args.size, extra_env)]
    if args.baseline:
        trees.insert(0, open_tree("baseline", args.baseline.resolve(), args.size, extra_env))
    times: dict[tuple[str, int], list[dict[str, Any]]] = {(t.label, lv): [] for t in trees for lv in meshes}
    for _ in range(args.rounds):
        for level, path in meshes.items():
            for tree in trees:
                times[tree.label, level].append(tree.ask(str(path)))
    for tree in trees:
        tree.close()
    env_note = f", child env {' '.join(args.child_env)}" if args.child_env else ""
    print(f"\n## Growth with mesh size, {args.size}x{args.size}, median of {args.rounds} rounds (ms){env_note}\n")
    header = "| faces | " + " | ".join(f"{c} ({t.label})" if len(trees) > 1 else c
                                        for c in COLUMNS for t in trees)
    print(header + (" | load ratio |" if len(trees) > 1 else " |"))
    print("|---:" * (1 + len(COLUMNS) * len(trees) + (len(trees) > 1)) + "|")
    for level in meshes:
        med = {t.label: {c: 1000 * statistics.median(r[c] for r in times[t.label, level]) for c in COLUMNS}
               for t in trees}
        faces = times[trees[0].label, level][0]["faces"]
        cells = [f"{med[t.label][c]:,.0f}" for c in COLUMNS for t in trees]
        ratio = [f"{med['this tree']['first load'] / med['baseline']['first load']:.2f}x"] if len(trees) > 1 else []
        print(f"| {faces:,} | " + " | ".join(cells + ratio) + " |")


if __name__ == "__main__":
    main()

"""Pen order: inkmesh's ``output.pen_order = optimize`` against vpype's ``linemerge linesort``.

    .venv/bin/pip install vpype==1.15.0      # the comparison only (pyproject extra "bench")
    .venv/bin/python bench/plotter_bench.py [--size 1024] [--repeat 5]

For each case (bunny and fandisk with the default lines; a hatched sphere and bunny) the SVG is drawn
once in drawing order (``pen_order = none``, pixels). Then, on the same paths:

- inkmesh: ``renderer.vector.page.on_page`` with pen order on (merge within 0.5 px,
  simplify 0.1 px, greedy nearest end, 2-opt), timed, interleaved with vpype's two runs;
- vpype (library, what its CLI commands run): ``LineCollection.merge(tolerance, flip=True)``
  then linesort's greedy nearest-end walk over a ``vp.LineIndex``, per layer, timed; at
  vpype's default tolerance (0.05 mm = 0.19 px) and at inkmesh's 0.5 px;
- vpype CLI once: ``vpype read in.svg linemerge linesort write out.svg`` (its travel only;
  the CLI's time is mostly start-up).

Pen-up travel is computed here from the written SVG files (path data parsed back, gaps
between consecutive paths summed per layer, in pixels of the drawing), by neither tool.
"""

from __future__ import annotations

import argparse
import re
import statistics
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.plan import PagePlan
from renderer.vector.page import on_page
from renderer.vector.svg import write_svg

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"
sys.path.append(str(Path(__file__).resolve().parents[1] / "tests"))  # meshgen; last, so tests/renderer shadows nothing
_NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_CMD = re.compile(r"([MLZmlzHVhvCc])([^MLZmlzHVhvCc]*)")


def svg_paths(svg: bytes) -> dict[str, list[np.ndarray]]:
    """Layer id -> polylines (absolute M/L/Z; polyline/line elements too), in viewBox units."""
    root = ET.fromstring(svg)
    out: dict[str, list[np.ndarray]] = {}
    for g in root.iter("{http://www.w3.org/2000/svg}g"):
        name = g.get("id") or g.get("{http://www.inkscape.org/namespaces/inkscape}label") or "?"
        lines: list[np.ndarray] = []
        for el in g:
            tag = el.tag.rsplit("}", 1)[-1]
            if tag == "path":
                cur: list[list[float]] = []
                for cmd, args in _CMD.findall(el.get("d", "")):
                    nums = [float(v) for v in _NUM.findall(args)]
                    pts = [nums[i:i + 2] for i in range(0, len(nums), 2)]
                    if cmd == "M":
                        if cur:
                            lines.append(np.array(cur))
                        cur = list(pts)
                    elif cmd == "L":
                        cur.extend(pts)
                    elif cmd in "Zz":
                        cur.append(cur[0])
                    else:
                        raise ValueError(f"path command {cmd} not expected")
                if cur:
                    lines.append(np.array(cur))
            elif tag == "polyline":
                nums = [float(v) for v in _NUM.findall(el.get("points", ""))]
                lines.append(np.array(nums).reshape(-1, 2))
            elif tag == "line":
                lines.append(np.array([[float(el.get(k, 0)) for k in ("x1", "y1")],
                                       [float(el.get(k, 0)) for k in ("x2", "y2")]]))
        if lines:
            out[name] = lines
    return out


def svg_travel(svg: bytes, width_px: float) -> tuple[float, int]:
    """Pen-up travel (pixels of the drawing) and path count, from the file alone."""
    root = ET.fromstring(svg)
    view_w = float(root.get("viewBox", "0 0 1 1").split()[2])
    total, count = 0.0, 0
    for lines in svg_paths(svg).values():
        count += len(lines)
        for a, b in zip(lines[:-1], lines[1:], strict=True):
            total += float(np.hypot(*(b[0] - a[-1])))
    return total * width_px / view_w, count


def vpype_order(path: Path, tolerance_px: float) -> tuple[Any, float]:
    import vpype as vp

    doc = vp.read_multilayer_svg(str(path), quantization=0.1)
    start = time.perf_counter()
    for layer_id in list(doc.layers):
        lc = doc.layers[layer_id]
        lc.merge(tolerance=tolerance_px, flip=True)
        if len(lc) < 2:
            continue
        index = vp.LineIndex(lc[1:], reverse=True)  # vpype_cli linesort, greedy
        new = lc.clone([lc[0]])
        while len(index) > 0:
            idx, reverse = index.find_nearest(new[-1][-1])
            line = index.pop(idx)
            if line is not None:
                new.append(np.flip(line) if reverse else line)
        doc.layers[layer_id] = new
    return doc, time.perf_counter() - start


def vpype_travel(doc: Any) -> tuple[float, int]:
    total, count = 0.0, 0
    for lc in doc.layers.values():
        count += len(lc)
        total += float(lc.pen_up_length()[0])
    return total, count


CASES: dict[str, tuple[str, dict[str, Any]]] = {
    "bunny": ("stanford-bunny.obj", {"output": {"svg_fill": "none"}}),
    "fandisk": ("fandisk.obj", {"output": {"svg_fill": "none"}}),
    "hatched sphere": ("sphere", {"fill": {"mode": "hatch"}, "output": {"svg_fill": "vector"}}),
    "hatched bunny": ("stanford-bunny.obj", {"fill": {"mode": "hatch"}, "output": {"svg_fill": "vector"}}),
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    from meshgen import uv_sphere_obj

    r = Renderer()
    tmp = Path(tempfile.mkdtemp(prefix="plotter-bench-"))
    print(f"Pen order at {args.size}², medians of {args.repeat} interleaved runs; travel in px of the drawing\n")
    print("| case | paths | travel: none | inkmesh | vpype .19 | vpype .5 | vpype CLI | ms: inkmesh | vpype .19 | "
          "vpype .5 |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for case, (mesh, params) in CASES.items():
        data = uv_sphere_obj(48, 96) if mesh == "sphere" else (MESHES / mesh).read_bytes()
        prepared = r.load(data, "sphere.obj" if mesh == "sphere" else mesh)
        out = {**params.get("output", {}), "format": "svg", "width": args.size, "height": args.size}
        request = RenderRequest.model_validate({**params, "output": out})
        drawing = r.render(prepared, request).drawing
        assert drawing is not None
        plain = write_svg(drawing)
        src = tmp / f"{case.replace(' ', '-')}.svg"
        src.write_bytes(plain)
        plan = PagePlan("px", args.size, args.size, 1.0, (0.0, 0.0), 2, True)
        times: list[float] = []
        vp_times: dict[float, list[float]] = {0.19: [], 0.5: []}
        vp_travel = {}
        for _ in range(args.repeat):  # interleaved: inkmesh, vpype .19, vpype .5, inkmesh, ...
            t = time.perf_counter()
            ours = on_page(drawing, plan)
            times.append(time.perf_counter() - t)
            for tol in vp_times:
                doc, seconds = vpype_order(src, tol)
                vp_times[tol].append(seconds)
                vp_travel[tol] = vpype_travel(doc)[0]
        vp_t = {tol: statistics.median(v) for tol, v in vp_times.items()}
        ours_svg = write_svg(replace(ours))
        (tmp / f"{src.stem}-inkmesh.svg").write_bytes(ours_svg)
        travel_none, paths = svg_travel(plain, args.size)
        travel_ours, _ = svg_travel(ours_svg, args.size)
        cli_out = tmp / f"{src.stem}-vpype.svg"
        subprocess.run([str(Path(sys.executable).with_name("vpype")), "read", str(src), "linemerge", "linesort",
                        "write", str(cli_out)], check=True, capture_output=True)
        travel_cli, _ = svg_travel(cli_out.read_bytes(), args.size)
        print(f"| {case} | {paths} | {travel_none:.0f} | {travel_ours:.0f} | {vp_travel[0.19]:.0f} | "
              f"{vp_travel[0.5]:.0f} | {travel_cli:.0f} | {1000 * statistics.median(times):.1f} | "
              f"{1000 * vp_t[0.19]:.1f} | {1000 * vp_t[0.5]:.1f} |")
    print(f"\nfiles in {tmp}")
    r.close()


if __name__ == "__main__":
    main()

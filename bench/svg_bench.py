"""SVG generation time, split by stage, against the PNG render of the same request.

    .venv/bin/python bench/svg_bench.py [--size 1024] [--repeat 7] [--meshes stanford-bunny fandisk]

Stages (medians over ``--repeat`` runs, mesh already loaded and on the GPU):
  visibility buffer  item buffer drawn and read back (``scale`` × the output size)
  edge sampling      the mesh projected, every line set's edges against the buffer: runs
  chaining           runs -> chained polylines -> simplified (visible and hidden)
  writing            the SVG text
  end to end         ``Renderer.render(...).svg()``, as the service calls it
  png                ``Renderer.render(...).png()`` of the same request in PNG
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.camera import make_view, screen_box
from renderer.gl.item_buffer import ItemTarget
from renderer.plan import plan_frame
from renderer.vector.drawing import SIMPLIFY_TOLERANCE, Fill, build_drawing, mesh_edge_runs, visibility_scale
from renderer.vector.polylines import chain_runs, simplify
from renderer.vector.svg import write_svg
from renderer.vector.visibility import Screen, edge_faces_of, edge_runs

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"


def median_ms(fn: Callable[[], Any], repeat: int) -> float:
    fn()  # warm: caches, targets, JIT of llvmpipe shaders
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1000


def bench(r: Renderer, name: str, size: int, repeat: int, params: dict[str, Any]) -> dict[str, float]:
    path = MESHES / f"{name}.obj"
    prepared = r.load(path.read_bytes(), path.name)
    request = RenderRequest.model_validate({**params, "output": {**params.get("output", {}),
                                                                 "format": "svg", "width": size, "height": size}})
    view = make_view(request.camera, prepared.center, prepared.radius, size, size)
    scale = visibility_scale(size, size)
    plan = plan_frame(prepared, request, view, vector=True)
    with r.current:  # the stages below call into the renderer's context directly
        gpu = r._gpu(prepared)
    features = prepared.features
    state: dict[str, Any] = {}

    item_size = (size * scale, size * scale)
    box = screen_box(view, prepared.mesh.bounds, item_size, margin=2)

    def items() -> None:
        with r.current:
            target = r.items.get(item_size, lambda: ItemTarget(r.ctx, *item_size))
            state["items"] = target.draw(r.programs["item"], gpu, view.mvp, box)

    def sampling() -> None:  # as build_drawing does it: the mesh-edge sets as one job, on both cores
        screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, view)
        state["screen"] = screen
        traced = mesh_edge_runs(prepared, plan.lines, screen, state["items"], scale)
        state["runs"] = [traced[i][1] if i in traced else
                         edge_runs(screen, s.edges, edge_faces_of(s.edges, features.edges, features.edge_faces),
                                   state["items"], scale, neighbours=prepared.face_neighbours)
                         for i, s in enumerate(plan.lines)]

    def chaining() -> None:
        state["lines"] = [simplify(chain_runs(runs.select(v), s.edges, state["screen"].points), SIMPLIFY_TOLERANCE)
                          for s, runs in zip(plan.lines, state["runs"], strict=True) for v in (True, False)]

    out = {"visibility buffer": median_ms(items, repeat), "edge sampling": median_ms(sampling, repeat),
           "chaining": median_ms(chaining, repeat)}
    drawing = build_drawing(prepared, plan, state["items"], scale, (size, size), "{}", Fill())
    out["writing"] = median_ms(lambda: write_svg(drawing), repeat)
    out["end to end"] = median_ms(lambda: r.render(prepared, request).svg(), repeat)
    png_request = request.model_copy(update={"output": request.output.model_copy(update={"format": "png"})})
    out["png"] = median_ms(lambda: r.render(prepared, png_request).png(), repeat)
    svg = r.render(prepared, request).svg()
    out["paths"] = svg.count(b"<path")
    out["kB"] = len(svg) / 1000
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--meshes", nargs="+", default=["stanford-bunny", "fandisk"])
    parser.add_argument("--hidden", default="off", choices=["off", "dashed"])
    parser.add_argument("--presets", nargs="+", default=[], help="e.g. hidden_line technical (instead of --hidden)")
    args = parser.parse_args()
    r = Renderer()
    print(f"{r.info.renderer}; {args.size}x{args.size}, median of {args.repeat}, hidden={args.hidden}")
    cases: dict[str, dict[str, Any]] = {p: {"preset": p} for p in args.presets} or {
        f"hidden {args.hidden}": {"lines": {"hidden": {"mode": args.hidden}}}}
    rows = {f"{name} {case}": bench(r, name, args.size, args.repeat, params)
            for case, params in cases.items() for name in args.meshes}
    keys = list(next(iter(rows.values())))
    print("| stage (ms) | " + " | ".join(rows) + " |")
    print("|---|" + "---|" * len(rows))
    for k in keys:
        print(f"| {k} | " + " | ".join(f"{rows[n][k]:.1f}" for n in rows) + " |")
    print("| svg / png | " + " | ".join(f"{rows[n]['end to end'] / rows[n]['png']:.2f}" for n in rows) + " |")
    r.close()


if __name__ == "__main__":
    main()

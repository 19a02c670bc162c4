"""Many-view benchmark (not a test): medians of interleaved runs, ratios in the same run.

1. N views in one request (``views``, a PNG sheet) against N single-view renders of the same
   cameras (each render + its PNG): the issue's bound is ≤ 1.05 × N × one view. Both with
   the mesh already prepared (the service's worker cache), and ``cold``: the mesh parsed and
   prepared in the timing, once for the sheet and once per single request (N uploads).
2. A 36-frame 512² turntable, end to end (36 renders + the animated WebP encode), against
   one 512² frame (render + PNG): the bound is ≤ 40 × one frame.

    PYTHONPATH=. .venv/bin/python bench/views_bench.py [--runs 7] [--mesh suzanne.obj] [--views 8]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from render_bench import interleaved_ms  # bench/ is sys.path[0] when run as a script

from api_schemas.request import RenderRequest
from renderer import Renderer

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"



def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--mesh", default="suzanne.obj")
    parser.add_argument("--views", type=int, default=8)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--preset", default="toon")
    args = parser.parse_args()
    renderer = Renderer()
    data = (MESHES / args.mesh).read_bytes()
    prepared = renderer.load(data, args.mesh)
    out: dict[str, Any] = {"width": args.size, "height": args.size}
    cameras = [{"azimuth": -180.0 + 360.0 * i / args.views, "elevation": 15.0} for i in range(args.views)]
    sheet = RenderRequest.model_validate({"preset": args.preset, "views": cameras, "output": {**out, "layout": "sheet"}})
    singles = [RenderRequest.model_validate({"preset": args.preset, "camera": c, "output": out}) for c in cameras]
    spin = RenderRequest.model_validate({"preset": args.preset, "turntable": {"frames": 36},
                                         "output": {"width": 512, "height": 512, "format": "webp"}})
    one512 = RenderRequest.model_validate({"preset": args.preset, "output": {"width": 512, "height": 512}})

    def cold_sheet() -> None:
        renderer.forget(prepared.mesh.content_hash)
        renderer.render_views(renderer.load(data, args.mesh), sheet).encode()

    def cold_singles() -> None:
        for r in singles:
            renderer.forget(prepared.mesh.content_hash)
            renderer.render(renderer.load(data, args.mesh), r).png()

    times = interleaved_ms({
        "sheet": lambda: renderer.render_views(renderer.load(data, args.mesh), sheet).encode(),
        "singles": lambda: [renderer.render(renderer.load(data, args.mesh), r).png() for r in singles],
        "cold_sheet": cold_sheet,
        "cold_singles": cold_singles,
    }, args.runs)
    n = args.views
    print(f"{args.mesh}, {args.preset}, {n} views of {args.size}², {renderer.info.renderer}; medians of {args.runs}")
    print(f"  warm  sheet {times['sheet']:8.1f} ms   {n} singles {times['singles']:8.1f} ms   "
          f"ratio {times['sheet'] / times['singles']:.3f} (bound 1.05)")
    print(f"  cold  sheet {times['cold_sheet']:8.1f} ms   {n} singles {times['cold_singles']:8.1f} ms   "
          f"ratio {times['cold_sheet'] / times['cold_singles']:.3f}")
    spin_times = interleaved_ms({
        "turntable": lambda: renderer.render_views(prepared, spin).encode(),
        "frame": lambda: renderer.render(prepared, one512).png(),
    }, args.runs)
    t, f = spin_times["turntable"], spin_times["frame"]
    print(f"  36-frame 512² WebP turntable {t:8.1f} ms   one 512² frame {f:6.1f} ms   "
          f"ratio {t / f:.1f} (bound 40)")


if __name__ == "__main__":
    main()

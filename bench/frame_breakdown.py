"""Where a frame's time goes (benchmark, not a test): each raster pass of one request timed
on its own, the GL queue drained (``ctx.finish``) before and after it, medians in ms of wall
clock and of this process's CPU time (llvmpipe's threads included).

    .venv/bin/python bench/frame_breakdown.py [--runs 7] [--size 1024] [--antialias 1 4]
                                              [--mesh stanford-bunny.obj] [--cases toon lambert ...]

Columns: the frame (``Renderer.render``, read-back included), the fill (surface pass), the
silhouette pass (texture, back faces, image space), the visible lines, the read-back (with
the MSAA resolve), and the rest: the plan, per-frame edge extraction (object-space
silhouettes), buffer uploads, Python. Draining the queue between passes costs a little
overlap, so the parts add up to slightly more than a frame measured whole. Two columns are
parts of the fill, not counted again in the rest: the back-face test's max-depth grid and
the back faces drawn through it (open surfaces, ``renderer/raster/passes/back_faces.py``).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from render_bench import MESHES, request  # noqa: E402

import renderer.gl.targets as targets  # noqa: E402
import renderer.raster.frame as frame  # noqa: E402
import renderer.raster.passes.fill as fill  # noqa: E402
from renderer import Renderer  # noqa: E402

CASES: dict[str, dict[str, Any]] = {
    "toon": {},  # the default request: toon + creases + object-space silhouettes + boundaries
    "lambert": {"preset": "lambert"},
    "wireframe polygon_offset": {"lines": {"wireframe": {"enabled": True}}},
    "silhouette texture": {"lines": {"silhouette": {"method": "texture"}}},
    "silhouette backface_lines": {"lines": {"silhouette": {"method": "backface_lines"}}},
    "silhouette image_space": {"lines": {"silhouette": {"method": "image_space"}}},
}
PASSES = {"draw_fill": "fill", "draw_silhouette_pass": "silhouette pass", "draw_visible": "lines"}
FILL_PARTS = ["of fill: grid", "of fill: back faces"]
Sample = tuple[float, float]  # (wall, cpu) seconds


def _timed(parts: dict[str, list[Sample]], name: str, fn: Callable[..., Any], ctx: Callable[[Any], Any]) -> Callable[..., Any]:
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        ctx(args[0]).finish()
        wall, cpu = time.perf_counter(), time.process_time()
        out = fn(*args, **kwargs)
        ctx(args[0]).finish()
        parts.setdefault(name, []).append((time.perf_counter() - wall, time.process_time() - cpu))
        return out
    return wrapper


def _time_back_faces(parts: dict[str, list[Sample]]) -> None:
    """Time the fill's grid and the back-face draw that follows it (the ``draw_in_scenes``
    call after ``build_grid``), inside the fill's own timing."""
    after_grid = [False]
    build_grid, draw_in_scenes = fill.build_grid, fill.draw_in_scenes
    timed_grid = _timed(parts, FILL_PARTS[0], build_grid, lambda t: t.ctx)
    timed_backs = _timed(parts, FILL_PARTS[1], draw_in_scenes, lambda vao: vao.ctx)

    def grid(t: Any) -> Any:
        after_grid[0] = True
        return timed_grid(t)

    def scenes(vao: Any, faces: int) -> None:
        if after_grid[0]:
            after_grid[0] = False
            timed_backs(vao, faces)
        else:
            draw_in_scenes(vao, faces)

    fill.build_grid = grid
    fill.draw_in_scenes = scenes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--antialias", type=int, nargs="+", default=[1, 4])
    parser.add_argument("--mesh", default="stanford-bunny.obj")
    parser.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    args = parser.parse_args()
    parts: dict[str, list[Sample]] = {}
    for fn_name, label in PASSES.items():
        setattr(frame, fn_name, _timed(parts, label, getattr(frame, fn_name), lambda t: t.ctx))
    targets.RenderTarget.read = _timed(parts, "read-back", targets.RenderTarget.read, lambda t: t.ctx)  # type: ignore[method-assign]
    _time_back_faces(parts)
    renderer = Renderer()
    prepared = renderer.load((MESHES / args.mesh).read_bytes(), args.mesh)
    columns = ["frame", *PASSES.values(), "read-back", "rest", *FILL_PARTS]
    print(f"{renderer.info.renderer}; {args.mesh} {args.size}x{args.size}, median of {args.runs} "
          "(ms, wall / CPU)\n")
    print("| case | AA | " + " | ".join(columns) + " |")
    print("|---|---|" + "---|" * len(columns))
    for aa in args.antialias:
        for case in args.cases:
            req = request(args.size, **{**CASES[case], "output": {"antialias": aa}})
            renderer.render(prepared, req)  # warm-up
            parts.clear()
            whole: list[Sample] = []
            for _ in range(args.runs):
                wall, cpu = time.perf_counter(), time.process_time()
                renderer.render(prepared, req)
                whole.append((time.perf_counter() - wall, time.process_time() - cpu))

            def med(samples: list[Sample], i: int) -> float:
                return 1000 * statistics.median(s[i] for s in samples) if samples else 0.0

            cells = {"frame": whole, **parts}
            values = {c: (med(cells.get(c, []), 0), med(cells.get(c, []), 1)) for c in columns if c != "rest"}
            summed = [*PASSES.values(), "read-back"]
            values["rest"] = tuple(values["frame"][i] - sum(values[c][i] for c in summed) for i in (0, 1))  # type: ignore[assignment]
            values = {c: values[c] for c in columns}
            print(f"| {case} | {aa} | " + " | ".join(f"{w:.1f} / {c:.1f}" for w, c in values.values()) + " |")
    renderer.close()


if __name__ == "__main__":
    main()

"""The SVG visibility's agreement with the ray-cast oracle of
``tests/renderer/vector/test_visibility.py``, three ways, per shared mesh (512², the test's
view and samples):

    PYTHONPATH=. .venv/bin/python scripts/visibility_agreement.py [meshes ...]

  strict     no slack; a sample near both layers (within the test's 0.6 px) agrees with
             neither answer
  nearest    no slack; such a sample takes the answer of the nearer layer (its own line)
  0.5 px     the test's slack: a ray from 0.5 px away may give the SVG's answer
  runs       no SVG: the state of each sample in the visibility's own runs (the edges of
             the oracle's line types traced alone) against the ray cast

The oracle comes from this script's tree; the renderer from ``PYTHONPATH``, so another
tree's renderer (``PYTHONPATH=/tmp/base``) is measured against the same oracle.
"""

from __future__ import annotations

import inspect
import sys
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import trimesh

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.camera import make_view
from renderer.gl.item_buffer import ItemTarget
from renderer.vector.drawing import visibility_scale
from renderer.vector.visibility import Screen, edge_faces_of, edge_runs

TESTS = Path(__file__).resolve().parents[1] / "tests"
sys.path.extend(str(TESTS / p) for p in ("", "renderer", "renderer/vector"))  # after the renderer

from test_visibility import _edge_types, _eye, _occluded, _params, agreement  # noqa: E402

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"


def runs_agreement(renderer: Renderer, prepared: Any, size: int = 512) -> dict[str, float]:
    """Per line type: the share of the test's samples whose state in ``edge_runs`` agrees
    with the ray cast (the same edges, samples and rays as ``agreement``)."""
    request = RenderRequest.model_validate(_params(azimuth=30.0, elevation=20.0))
    view = make_view(request.camera, prepared.center, prepared.radius, size, size)
    result = renderer.render(prepared, request)
    scale = visibility_scale(size, size)
    with renderer.current:
        target = ItemTarget(renderer.ctx, size * scale, size * scale)
        items = target.draw(renderer.programs["item"], renderer._gpu(prepared), view.mvp)
        target.release()
    mesh = trimesh.Trimesh(prepared.mesh.vertices, prepared.mesh.faces, process=False)
    eye = _eye(result.provenance)
    rays = trimesh.ray.ray_triangle.RayMeshIntersector(mesh)
    eps = 1e-6 * float(np.linalg.norm(mesh.extents))
    screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, view)
    f = prepared.features
    extra = {"neighbours": prepared.face_neighbours} if "neighbours" in inspect.signature(edge_runs).parameters else {}
    rng = np.random.default_rng(0)
    out = {}
    t = np.linspace(0.05, 0.95, 7)
    for kind, (edges, faces) in _edge_types(mesh, eye, request.lines.crease.angle).items():
        if len(edges) == 0:
            continue
        if len(edges) > 500:
            pick = np.sort(rng.choice(len(edges), 500, replace=False))
            edges, faces = edges[pick], faces[pick]
        a, b = mesh.vertices[edges[:, 0]], mesh.vertices[edges[:, 1]]
        pts = (a[:, None] + (b - a)[:, None] * t[None, :, None]).reshape(-1, 3)
        occluded = _occluded(rays, pts, eye, np.repeat(faces, len(t), axis=0), eps).reshape(-1, len(t))
        flip = edges[:, 0] > edges[:, 1]
        rows = np.sort(edges, axis=1).astype(np.int32)
        at = np.where(flip[:, None], 1 - t[None], t[None])
        runs = edge_runs(screen, rows, edge_faces_of(rows, f.edges, f.edge_faces), items, scale, **extra)
        state = np.full(at.shape, -1)
        for e, t0, t1, seen in zip(runs.edge, runs.t0, runs.t1, runs.visible, strict=True):
            state[e, (at[e] >= t0) & (at[e] <= t1)] = seen
        out[kind] = float(np.where(occluded, state == 0, state == 1).mean())
    return out


def main() -> None:
    names = sys.argv[1:] or ["stanford-bunny.obj", "fandisk.obj"]
    renderer = Renderer()

    def scene(name: str) -> Any:
        path = MESHES / name
        return SimpleNamespace(renderer=renderer, prepared=renderer.load(path.read_bytes(), path.name))

    print("| mesh | line type | strict | nearest | 0.5 px | runs | samples |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for name in names:
        ways = {label: agreement(scene, name, _params(azimuth=30.0, elevation=20.0), max_edges=500, **kw)
                for label, kw in (("strict", {}), ("nearest", {"nearest": True}), ("slack", {"slack_px": 0.5}))}
        kinds = list(ways["strict"])
        runs = runs_agreement(renderer, scene(name).prepared)
        for kind in [*kinds, "all"]:
            def share(label: str, kind: str = kind, ways: dict[str, Any] = ways) -> float:
                r = ways[label]
                if kind == "all":
                    return sum(f * n for f, n in r.values()) / sum(n for _, n in r.values())
                return r[kind][0]
            count = sum(n for _, n in ways["strict"].values()) if kind == "all" else ways["strict"][kind][1]
            counts = {k: n for k, (_, n) in ways["strict"].items()}
            own = (sum(runs[k] * counts[k] for k in kinds) / sum(counts.values())) if kind == "all" else runs[kind]
            print(f"| {name} | {kind} | {share('strict'):.1%} | {share('nearest'):.1%} | {share('slack'):.1%} "
                  f"| {own:.1%} | {count} |")
    renderer.close()


if __name__ == "__main__":
    main()

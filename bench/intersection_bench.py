"""Intersection lines benchmark (not a test): the once-per-mesh triangle–triangle pass on a
1M-face torus that crosses nowhere (target ≤ 1.5 s), on two crossing tori, and on the shared
meshes; medians of ``--runs``.

    .venv/bin/python bench/intersection_bench.py [--runs 3]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
import trimesh

from renderer.features import compute_features
from renderer.intersections import intersection_segments
from renderer.mesh import Mesh, load_mesh

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"


def torus(major_sections: int, minor_sections: int, shift: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    t = trimesh.creation.torus(major_radius=1.0, minor_radius=0.4, major_sections=major_sections,
                               minor_sections=minor_sections)
    return t.vertices + [shift, 0.0, 0.0], t.faces


def as_mesh(parts: list[tuple[np.ndarray, np.ndarray]]) -> Mesh:
    vertices, faces, base = [], [], 0
    for v, f in parts:
        vertices.append(v)
        faces.append(f + base)
        base += len(v)
    text = "".join(f"v {x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in np.vstack(vertices))
    text += "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in np.vstack(faces))
    return load_mesh(text.encode(), "obj", max_faces=4_000_000, max_bytes=1 << 30)


def measure(name: str, mesh: Mesh, runs: int) -> None:
    f = compute_features(mesh)
    times, count = [], 0
    for _ in range(runs):
        start = time.perf_counter()
        count = len(intersection_segments(mesh.vertices, mesh.faces, f.face_normals, f.edge_faces).edges)
        times.append(time.perf_counter() - start)
    print(f"| {name} | {len(mesh.faces):,} | {1000 * statistics.median(times):.0f} | {count:,} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    print("| mesh | faces | intersection pass (ms) | segments |")
    print("|---|---|---|---|")
    measure("torus, crosses nowhere", as_mesh([torus(1000, 500)]), args.runs)
    measure("two tori crossing", as_mesh([torus(500, 250), torus(500, 250, shift=1.0)]), args.runs)
    for path in sorted(MESHES.iterdir()):
        measure(path.stem, load_mesh(path.read_bytes(), path.name), args.runs)


if __name__ == "__main__":
    main()

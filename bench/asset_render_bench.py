"""Rendering in the asset's colors (benchmark, not a test): medians, interleaved, 1024².

1. The bunny with a texture (UVs from a spherical projection, a 1024² noise texture) in toon
   with ``fill.source = asset`` against the same mesh with ``source = uniform``.
2. The bunny split into 64 materials (faces by angle around the vertical axis, each its own
   base color) against its single-material twin, both ``source = asset``.

    .venv/bin/python bench/asset_render_bench.py [--runs 9] [--size 1024]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import PIL.Image
import trimesh
from trimesh.visual.material import PBRMaterial
from trimesh.visual.texture import TextureVisuals

sys.path.insert(0, str(Path(__file__).resolve().parent))
from render_bench import MESHES, interleaved  # noqa: E402

from api_schemas.request import RenderRequest  # noqa: E402
from renderer import Renderer  # noqa: E402


def bunny() -> trimesh.Trimesh:
    mesh = trimesh.load(MESHES / "stanford-bunny.obj", force="mesh", process=False)
    assert isinstance(mesh, trimesh.Trimesh)
    return mesh


def glb(scene: trimesh.Scene | trimesh.Trimesh) -> bytes:
    return bytes(scene.export(file_type="glb"))


def textured(mesh: trimesh.Trimesh) -> bytes:
    d = mesh.vertices - mesh.vertices.mean(axis=0)
    uv = np.c_[0.5 + np.arctan2(d[:, 0], d[:, 2]) / (2 * np.pi), 0.5 + np.arcsin(d[:, 1] / np.linalg.norm(d, axis=1)) / np.pi]
    rng = np.random.default_rng(1)
    image = PIL.Image.fromarray(rng.integers(0, 256, (1024, 1024, 4), dtype=np.uint8), "RGBA")
    mesh = mesh.copy()
    mesh.visual = TextureVisuals(uv=uv, material=PBRMaterial(name="noise", baseColorTexture=image))
    return glb(mesh)


def many_materials(mesh: trimesh.Trimesh, count: int) -> bytes:
    """``count`` submeshes by azimuth of the face centroids, each its own flat base color."""
    c = mesh.triangles_center - mesh.vertices.mean(axis=0)
    sector = ((np.arctan2(c[:, 0], c[:, 2]) + np.pi) / (2 * np.pi) * count).astype(int) % count
    scene = trimesh.Scene()
    rng = np.random.default_rng(2)
    for k in range(count):
        part = mesh.submesh([np.flatnonzero(sector == k)], append=True)
        color = (*rng.uniform(0.2, 1.0, 3), 1.0)
        part.visual = TextureVisuals(material=PBRMaterial(name=f"m{k}", baseColorFactor=color))
        scene.add_geometry(part, node_name=f"part{k}")
    return glb(scene)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--antialias", type=int, nargs="+", default=[4],
                        help="antialias levels of the textured case (the request's default is 4)")
    args = parser.parse_args()
    r = Renderer()
    mesh = bunny()

    def request(source: str, antialias: int = 4) -> RenderRequest:
        return RenderRequest.model_validate({"fill": {"mode": "toon", "source": source},
                                             "output": {"width": args.size, "height": args.size,
                                                        "antialias": antialias}})

    print(f"{r.info.renderer}; {args.size}x{args.size}, median of {args.runs}, interleaved\n")
    print("| case | ms | baseline ms | ratio | CPU ms | baseline CPU ms | CPU ratio | target |")
    print("|---|---|---|---|---|---|---|---|")
    tex = r.load(textured(mesh), "bunny.glb")
    for aa in args.antialias:
        t, c = interleaved({"asset": lambda: r.render(tex, request("asset", aa)).image,
                            "uniform": lambda: r.render(tex, request("uniform", aa)).image}, args.runs)
        print(f"| textured toon vs source=uniform, antialias {aa} | {t['asset']:.1f} | {t['uniform']:.1f} | "
              f"{t['asset'] / t['uniform']:.2f}x | {c['asset']:.1f} | {c['uniform']:.1f} | "
              f"{c['asset'] / c['uniform']:.2f}x | <= 1.15x |")
    many = r.load(many_materials(mesh, 64), "bunny64.glb")
    one = r.load(many_materials(mesh, 1), "bunny1.glb")
    t, c = interleaved({"64": lambda: r.render(many, request("asset")).image,
                        "1": lambda: r.render(one, request("asset")).image}, args.runs)
    print(f"| 64 materials vs 1 (asset colors) | {t['64']:.1f} | {t['1']:.1f} | {t['64'] / t['1']:.2f}x | "
          f"{c['64']:.1f} | {c['1']:.1f} | {c['64'] / c['1']:.2f}x | <= 1.3x |")
    print(f"\nmaterials: {len(many.mesh.materials)} vs {len(one.mesh.materials)}; faces {len(many.mesh.faces):,}")
    r.close()


if __name__ == "__main__":
    main()

"""Asset parsing benchmark (not a test): a ~50 MB textured GLB against the same geometry
without its texture, interleaved so background load hits each alike.

    .venv/bin/python bench/asset_bench.py [--runs 7] [--faces 1200000] [--texture 2304]

Target (issue 12): parsing the textured GLB takes at most 2x the untextured one. Textures are
decoded on first use, so parsing reads only image headers; the last column shows what a
renderer pays later to decode the pixels.
"""

from __future__ import annotations

import argparse
import functools
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# the repository first (its renderer package, not tests/renderer), then tests/ for assetgen
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from assetgen import grid_glb  # noqa: E402
from render_bench import interleaved_ms  # noqa: E402

from renderer.mesh import load_mesh  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--faces", type=int, default=1_200_000)
    parser.add_argument("--texture", type=int, default=2304, help="texture side in pixels")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        paths = {
            "textured": grid_glb(args.faces, texture_side=args.texture),
            "untextured (UVs, flat material)": grid_glb(args.faces),
            "bare geometry (no UVs, no material)": grid_glb(args.faces, uv=False),
        }
        files: dict[str, Path] = {}
        for i, (name, data) in enumerate(paths.items()):
            files[name] = Path(tmp) / f"{i}.glb"
            files[name].write_bytes(data)
        del paths
        blobs = {name: path.read_bytes() for name, path in files.items()}  # parse from memory, as uploads arrive
        loads = {name: functools.partial(load_mesh, blob, "model.glb") for name, blob in blobs.items()}
        medians = interleaved_ms(loads, args.runs)
        mesh = load_mesh(blobs["textured"], "model.glb")
        texture = mesh.materials[0].texture
        assert texture is not None
        start = time.perf_counter()
        texture.pixels  # noqa: B018 - the decode a renderer pays on first use
        decode = 1000 * (time.perf_counter() - start)
        faces = len(mesh.faces)
        base = medians["untextured (UVs, flat material)"]
        print(f"\n## GLB parse, {faces:,} faces, texture {args.texture}², median of {args.runs} (ms)\n")
        print("| file | size | parse | ratio to untextured |")
        print("|---|---|---|---|")
        for name, ms in medians.items():
            size = files[name].stat().st_size / 2**20
            print(f"| {name} | {size:.1f} MiB | {ms:.0f} | {ms / base:.2f} |")
        print(f"\ntexture decode on first use (not part of parsing): {decode:.0f} ms")


if __name__ == "__main__":
    main()

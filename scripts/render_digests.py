"""SHA-256 of every gallery variant on every shared mesh, as PNG pixels and as SVG bytes.

A refactor that must not change what is drawn writes the digests before and compares after:

    .venv/bin/python scripts/render_digests.py --write /tmp/before.json
    ... change the code ...
    .venv/bin/python scripts/render_digests.py --compare /tmp/before.json

Pixels are hashed (not PNG files) so an encoder change is not a drawing change; SVG text is
hashed whole. ``tests/renderer/test_digests.py`` runs a small subset against its own render.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from api_schemas.request import RenderRequest
from renderer import InkmeshError, Renderer

sys.path.insert(0, str(Path(__file__).resolve().parent))
from gallery import VARIANTS  # noqa: E402

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"
# beyond the gallery: the paths it does not take (orthographic, each antialias path, the
# raster SVG fill, fill none under x-ray, halos over creases, the wireframe the fill inks at AA 1)
EXTRA: dict[str, dict[str, Any]] = {
    "ortho-technical": {"preset": "technical", "camera": {"projection": "orthographic", "azimuth": 30}},
    "aa1-toon": {"output": {"antialias": 1}},
    "aa2-hidden": {"preset": "hidden_line", "output": {"antialias": 2}},
    "svgraster-technical": {"preset": "technical", "output": {"svg_fill": "raster"}},
    "xray-nofill": {"fill": {"mode": "none"}, "lines": {"hidden": {"mode": "show"}}},
    "halo-dashed": {"preset": "halo", "lines": {"hidden": {"mode": "dashed"}, "halo": {"width": 2}}},
    "aa1-wireframe": {"preset": "wireframe", "output": {"antialias": 1}},
    "wire-texture-nofill": {"fill": {"mode": "none"}, "lines": {"wireframe": {"enabled": True, "method": "texture"}}},
}


def digests(size: int, meshes: Path = MESHES, *, svg: bool = True) -> dict[str, str]:
    renderer = Renderer()
    out: dict[str, str] = {}
    try:
        for mesh_path in sorted(meshes.iterdir()):
            prepared = renderer.load(mesh_path.read_bytes(), mesh_path.name)
            for name, params in {**VARIANTS, **EXTRA}.items():
                formats = ["png", "svg"] if svg else ["png"]
                for fmt in formats:
                    out_params: dict[str, Any] = {
                        **params.get("output", {}), "width": size, "height": size, "format": fmt,
                    }
                    if fmt == "svg":
                        out_params.setdefault("svg_fill", "vector")
                    key = f"{mesh_path.stem}/{name}/{fmt}"
                    try:  # a variant may fix its format (the plotter preset is SVG only)
                        request = RenderRequest.model_validate({**params, "output": out_params})
                    except ValidationError:
                        out[key] = "invalid request"
                        continue
                    try:
                        result = renderer.render(prepared, request)
                        data = result.svg() if fmt == "svg" else result.image.tobytes()
                    except InkmeshError as exc:
                        out[key] = f"error: {type(exc).__name__}"
                        continue
                    out[key] = hashlib.sha256(data).hexdigest()
    finally:
        renderer.close()
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--meshes", type=Path, default=MESHES)
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", type=Path)
    group.add_argument("--compare", type=Path)
    args = parser.parse_args()
    now = digests(args.size, args.meshes)
    if args.write:
        args.write.write_text(json.dumps(now, indent=1, sort_keys=True))
        print(f"{len(now)} digests written to {args.write}")
        return
    before = json.loads(args.compare.read_text())
    changed = sorted(k for k in before.keys() | now.keys() if before.get(k) != now.get(k))
    for key in changed:
        print(f"changed: {key}")
    print(f"{len(now) - len(changed)} of {len(now)} renders identical, {len(changed)} changed")
    sys.exit(1 if changed else 0)


if __name__ == "__main__":
    main()

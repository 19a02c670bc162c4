"""Render every preset and every line method on every shared mesh into a folder, plus one
contact sheet per mesh, so the whole output can be looked at at once.

    .venv/bin/python scripts/gallery.py [--meshes ../shared/meshes] [--out gallery] [--size 512]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from PIL import Image, ImageDraw

from api_schemas.presets import PRESETS
from api_schemas.request import RenderRequest
from renderer import InkmeshError, Renderer

VARIANTS: dict[str, dict[str, Any]] = {
    **{f"preset-{name}": {"preset": name} for name in PRESETS},
    **{f"wire-{m}": {"preset": "wireframe", "lines": {"wireframe": {"method": m}}}
       for m in ("polygon_offset", "stencil", "texture")},
    **{f"silhouette-{m}": {"preset": "flat", "fill": {"mode": "flat", "color": "#f0f0f0"},
                           "lines": {"silhouette": {"method": m, "width": 3.0}}}
       for m in ("object_space", "smooth", "texture", "backface_lines", "backface_fill", "image_space")},
    "lines-intersection": {"preset": "flat", "fill": {"mode": "flat", "color": "#f0f0f0"},
                           "lines": {"intersection": {"enabled": True, "color": "#d01010", "width": 2.0}}},
    "lines-light_contour": {"fill": {"mode": "toon"}, "light": {"direction": [1.0, 0.4, 0.1]},
                            "lines": {"light_contour": {"enabled": True, "color": "#1040c0", "width": 2.0}}},
    "hidden-levels": {"preset": "hidden_line", "lines": {"hidden": {"levels": 2, "style_by_level": [
        {"mode": "dashed", "color": "#3060c0"}, {"mode": "faint", "color": "#b0b0b0"}]}}},
    "stroke-dash-depth": {"preset": "flat", "fill": {"mode": "flat", "color": "#f0f0f0"}, "lines": {
        "silhouette": {"width": 3.0, "stroke": {"dash": [14.0, 6.0], "caps": "butt",
                                                 "thickness_by_depth": {"near": 1.5, "far": 0.4}}}}},
    "hidden-faint": {"preset": "hidden_line", "lines": {"hidden": {"mode": "faint"}}},
    "toon-linear": {"fill": {"mode": "toon", "ramp_filter": "linear"}},
    "transparent": {"output": {"background": "transparent"}},
    **{f"hatch-{space}": {"fill": {"mode": "hatch", "space": space}} for space in ("screen", "object")},
    "hatch-svg": {"fill": {"mode": "hatch"}, "output": {"format": "svg", "svg_fill": "vector"}},
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--meshes", type=Path, default=Path(__file__).resolve().parents[2] / "shared" / "meshes")
    parser.add_argument("--out", type=Path, default=Path("gallery"))
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--only", help="render only variants whose name contains this")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    renderer = Renderer()
    variants = {k: v for k, v in VARIANTS.items() if not args.only or args.only in k}
    for mesh_path in sorted(args.meshes.iterdir()):
        prepared = renderer.load(mesh_path.read_bytes(), mesh_path.name)
        tiles: list[tuple[str, Image.Image]] = []
        for name, params in variants.items():
            params = {**params, "output": {**params.get("output", {}), "width": args.size, "height": args.size}}
            start = time.perf_counter()
            try:
                result = renderer.render(prepared, RenderRequest.model_validate(params))
            except InkmeshError as exc:
                print(f"{mesh_path.stem:16s} {name:28s} skipped: {exc}")
                continue
            if result.drawing is not None:  # SVG variants: the SVG, and its rasterisation as the tile
                path = args.out / f"{mesh_path.stem}--{name}.svg"
                path.write_bytes(result.svg())
                tile = svg_tile(result.svg(), args.size)
            else:
                path = args.out / f"{mesh_path.stem}--{name}.png"
                path.write_bytes(result.png())
                tile = Image.fromarray(result.image)
            print(f"{mesh_path.stem:16s} {name:28s} {1000 * (time.perf_counter() - start):7.1f} ms  {path}")
            tiles.append((name, tile))
        sheet(tiles, args.size).save(args.out / f"{mesh_path.stem}--sheet.png")


def svg_tile(svg: bytes, size: int) -> Image.Image:
    import io

    import cairosvg  # test extra: rasterises the SVG variants for the contact sheet

    png = cairosvg.svg2png(bytestring=svg, output_width=size, output_height=size)
    return Image.open(io.BytesIO(png)).convert("RGBA")


def sheet(tiles: list[tuple[str, Image.Image]], size: int, columns: int = 5) -> Image.Image:
    thumb = size // 2
    rows = (len(tiles) + columns - 1) // columns
    out = Image.new("RGB", (columns * thumb, rows * (thumb + 14)), "#ffffff")
    draw = ImageDraw.Draw(out)
    for i, (name, image) in enumerate(tiles):
        x, y = (i % columns) * thumb, (i // columns) * (thumb + 14)
        flat = Image.new("RGB", image.size, "#dddddd")  # checker-free: grey under transparency
        flat.paste(image, mask=image.split()[3])
        out.paste(flat.resize((thumb, thumb), Image.LANCZOS), (x, y + 14))
        draw.text((x + 3, y + 1), name, fill="#000000")
    return out


if __name__ == "__main__":
    main()

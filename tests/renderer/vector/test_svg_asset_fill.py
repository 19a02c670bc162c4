"""``svg_fill = vector`` in the asset's colors: regions per (material, color), posterized."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np

sys.path.append(str(Path(__file__).resolve().parents[2]))  # tests/: assetgen
from assetgen import RED_FACTOR, two_material_glb, vertex_colored_ply  # noqa: E402

from api_schemas.request import RenderRequest  # noqa: E402
from renderer import Renderer  # noqa: E402
from renderer.vector.fill import MAX_COLORS_PER_MATERIAL  # noqa: E402


def fill_colors(svg: bytes) -> list[tuple[int, int, int]]:
    """The fill colors of the vector fill layer's regions."""
    layer = svg.split(b'id="fill"', 1)[1].split(b"</g>", 1)[0].decode()
    return [tuple(int(h[i:i + 2], 16) for i in (0, 2, 4)) for h in re.findall(r'fill="#([0-9a-f]{6})"', layer)]


def render_svg(renderer: Renderer, data: bytes, name: str, fill: dict) -> bytes:  # type: ignore[type-arg]
    prepared = renderer.load(data, name)
    request = RenderRequest.model_validate({
        "fill": fill, "camera": {"azimuth": 200, "elevation": 35},
        "output": {"format": "svg", "svg_fill": "vector", "width": 128, "height": 128}})
    return renderer.render(prepared, request).svg()


def test_untextured_material_gives_one_region_per_tone_of_its_color(renderer: Renderer) -> None:
    tones = {"count": 4, "dark": 0.3}
    svg = render_svg(renderer, two_material_glb(), "a.glb",
                     {"mode": "toon", "tones": tones, "specular": {"enabled": False}})
    colors = np.array(fill_colors(svg), float)
    red = np.round(np.outer(np.linspace(0.3, 1.0, 4), RED_FACTOR[:3]) * 255)
    reds = [c for c in colors if np.abs(red - c).max(axis=1).min() <= 1]
    assert len(reds) >= 2  # the box shows at least two bands of its own color
    uniform = render_svg(renderer, two_material_glb(), "a.glb",
                         {"mode": "toon", "tones": tones, "specular": {"enabled": False}, "source": "uniform"})
    assert not any(np.abs(red - c).max(axis=1).min() <= 1 for c in np.array(fill_colors(uniform), float))


def test_vertex_colors_are_posterized_to_at_most_16_colors_per_material(renderer: Renderer) -> None:
    svg = render_svg(renderer, vertex_colored_ply(), "cube.ply", {"mode": "flat"})
    colors = fill_colors(svg)
    assert 4 < len(set(colors)) <= MAX_COLORS_PER_MATERIAL  # one material (none): one palette

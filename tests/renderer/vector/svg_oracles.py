"""Reading inkmesh SVGs back, independently of the writer: layers, path points, rasterising."""

from __future__ import annotations

import io
import json
import re
import xml.etree.ElementTree as ET
from typing import Any

import numpy as np
import pytest
from numpy.typing import NDArray
from PIL import Image

SVG = "{http://www.w3.org/2000/svg}"
INKSCAPE = "{http://www.inkscape.org/namespaces/inkscape}"
_NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_CMD = re.compile(r"([MLZmlz])([^MLZmlz]*)")


def parse(svg: bytes) -> ET.Element:
    return ET.fromstring(svg)


def layers(root: ET.Element) -> dict[str, ET.Element]:
    """Top-level ``<g>`` layers by id, in document order."""
    return {g.get("id", ""): g for g in root.findall(f"{SVG}g")}


def metadata(root: ET.Element) -> dict[str, Any]:
    node = root.find(f"{SVG}metadata")
    assert node is not None and node.get("id") == "inkmesh"
    value: dict[str, Any] = json.loads(node.text or "")
    return value


def polylines(d: str) -> list[NDArray[np.float64]]:
    """Absolute M/L/Z path data -> list of (n, 2) point arrays (Z repeats the first point)."""
    out: list[list[list[float]]] = []
    for cmd, args in _CMD.findall(d):
        nums = [float(v) for v in _NUM.findall(args)]
        pts = [nums[i:i + 2] for i in range(0, len(nums), 2)]
        if cmd == "M":
            out.append(pts)
        elif cmd == "L":
            out[-1].extend(pts)
        elif cmd == "Z":
            out[-1].append(out[-1][0])
    return [np.array(p, dtype=np.float64) for p in out]


def layer_lines(g: ET.Element) -> list[NDArray[np.float64]]:
    """Every polyline drawn in a layer's own stroke (halo strokes, which set their own
    ``stroke``, left out)."""
    lines = []
    for path in g.iter(f"{SVG}path"):
        if path.get("stroke") is None:
            lines.extend(polylines(path.get("d", "")))
    return lines


def segments(lines: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    """(s, 2, 2) float64: consecutive point pairs of every polyline."""
    parts = [np.stack([p[:-1], p[1:]], axis=1) for p in lines if len(p) > 1]
    return np.concatenate(parts) if parts else np.zeros((0, 2, 2))


def distance_to_segments(points: NDArray[np.float64], segs: NDArray[np.float64]) -> NDArray[np.float64]:
    """(n,) float64: distance of each point to the nearest segment (inf if none)."""
    if len(segs) == 0:
        return np.full(len(points), np.inf)
    out = np.empty(len(points))
    a, b = segs[:, 0], segs[:, 1]
    ab = b - a
    denom = np.maximum((ab * ab).sum(axis=1), 1e-12)
    for lo in range(0, len(points), 512):
        p = points[lo:lo + 512, None, :]
        t = np.clip(((p - a) * ab).sum(axis=-1) / denom, 0, 1)
        near = a + t[..., None] * ab
        out[lo:lo + 512] = np.sqrt(((p - near) ** 2).sum(axis=-1)).min(axis=1)
    return out


def rasterise(svg: bytes) -> NDArray[np.uint8]:
    """(h, w, 4) uint8 RGBA through cairosvg (skips where libcairo is missing)."""
    try:
        import cairosvg
    except (ImportError, OSError) as exc:  # OSError: cairocffi found no libcairo
        pytest.skip(f"cairosvg unavailable: {exc}")
    png = cairosvg.svg2png(bytestring=svg)
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))


def without_metadata(svg: bytes) -> bytes:
    """The SVG less its metadata (which holds the whole request and so always differs)."""
    return re.sub(rb"<metadata[^>]*>.*?</metadata>", b"", svg, flags=re.S)

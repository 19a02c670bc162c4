"""SVG writer: a :class:`Drawing` -> SVG 1.1 bytes, one ``<g>`` layer per line type.

Layers are Inkscape layers (``inkscape:groupmode="layer"``, ``inkscape:label``), which plotter
tools (vpype, AxiDraw's Inkscape extension) also read as pens. Bottom to top: the fill,
hidden lines, then the line types in drawing order (silhouettes last). A layer's stroke
style sits on its ``<g>``; each polyline is one ``<path>`` (``Z`` closes loops).

With a halo every line is preceded by a wider background-coloured stroke (shortened at open
ends), lines sorted far to near within their layer, so nearer strokes cut farther ones;
across layers, the layer order decides, as pens do.

Output depends only on the drawing: coordinates rounded to ``DECIMALS`` places, trailing
zeros dropped, no dates, attributes and elements in a fixed order.
"""

from __future__ import annotations

import base64
from dataclasses import dataclass
from xml.sax.saxutils import escape, quoteattr

import numpy as np

from renderer.style import hex8
from renderer.vector.fill import Region
from renderer.vector.polylines import Polylines

DECIMALS = 2
_NS = ('xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
       'xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"')


@dataclass(frozen=True)
class Stroke:
    color: str  # CSS hex: #rgb, #rrggbb or #rrggbbaa
    width: float  # pixels
    dash: float = 0.0  # dash and gap length in pixels; 0 = solid


@dataclass(frozen=True, eq=False)
class Halo:
    """Background-coloured strokes under the lines: ``lines[i]`` lies under ``of_line[i]``."""

    lines: Polylines
    of_line: np.ndarray  # (h,) int64
    stroke: Stroke


@dataclass(frozen=True, eq=False)
class Styled:
    """A styled layer's strokes: filled ``outlines``, or for constant widths the centre
    ``lines`` stroked with ``caps``; in ``opacity``. ``triangles`` (t, 3, 2): the same area,
    which the PNG of the request draws (not written)."""

    outlines: Polylines
    lines: Polylines
    constant: bool
    caps: str
    opacity: float
    triangles: np.ndarray


@dataclass(frozen=True, eq=False)
class LineLayer:
    name: str  # the <g> id and Inkscape label
    stroke: Stroke
    lines: Polylines
    halo: Halo | None = None
    styled: Styled | None = None


@dataclass(frozen=True)
class Page:
    """The paper: ``width`` x ``height`` in ``unit`` ("" for px, "mm", "in"), coordinates in
    that unit to ``decimals`` places; ``box``: (x, y, w, h) of the drawing's own frame on it
    (where the raster fill goes)."""

    width: float
    height: float
    unit: str
    decimals: int
    box: tuple[float, float, float, float]


@dataclass(frozen=True, eq=False)
class Drawing:
    width: int
    height: int
    title: str
    metadata: str  # JSON text for <metadata id="inkmesh">
    background: str | None  # CSS hex, None = transparent
    layers: list[LineLayer]
    raster_fill: bytes | None = None  # PNG of the fill pass
    vector_fill: list[Region] | None = None  # stacked tone regions, bottom first
    page: Page | None = None  # None: width x height pixels, coordinates in pixels


def write_svg(d: Drawing) -> bytes:
    page = _page(d)
    out = svg_head(page.width, page.height, d.title, d.metadata, unit=page.unit, places=page.decimals)
    if d.background is not None:
        out.append(background_rect(page.width, page.height, d.background, page.decimals))
    out.extend(drawing_layers(d))
    out.append("</svg>\n")
    return "".join(out).encode("utf-8")


def _page(d: Drawing) -> Page:
    return d.page or Page(d.width, d.height, "", DECIMALS, (0.0, 0.0, d.width, d.height))


def svg_head(width: float, height: float, title: str, metadata: str, *, unit: str = "",
             places: int = DECIMALS) -> list[str]:
    """The XML declaration, the ``<svg>`` start tag (size in ``unit``), ``<title>`` and ``<metadata>``."""
    w, h = num(width, places), num(height, places)
    return [
        '<?xml version="1.0" encoding="UTF-8" standalone="no"?>\n',
        f'<svg {_NS} version="1.1" width="{w}{unit}" height="{h}{unit}" '
        f'viewBox="0 0 {w} {h}">\n',
        f"<title>{escape(title)}</title>\n",
        f'<metadata id="inkmesh">{escape(metadata)}</metadata>\n',
    ]


def background_rect(width: float, height: float, color: str, places: int = DECIMALS) -> str:
    w, h = num(width, places), num(height, places)
    return f'<rect id="background" x="0" y="0" width="{w}" height="{h}" {paint("fill", color)}/>\n'


def drawing_layers(d: Drawing, prefix: str = "") -> list[str]:
    """The fill and line layers of ``d``, bottom first; each ``<g>`` id is ``prefix`` + the
    layer name (ids stay unique when several drawings share one SVG), its label the name."""
    out: list[str] = []
    page = _page(d)
    places = page.decimals
    if d.raster_fill is not None:
        href = "data:image/png;base64," + base64.b64encode(d.raster_fill).decode("ascii")
        out.append(_layer_open("fill", "", prefix))
        bx, by, bw, bh = (num(v, places) for v in page.box)
        out.append(f'<image x="{bx}" y="{by}" width="{bw}" height="{bh}" '
                   f'preserveAspectRatio="none" xlink:href="{href}"/>\n</g>\n')
    if d.vector_fill is not None:
        out.append(_layer_open("fill", 'stroke="none" fill-rule="evenodd"', prefix))
        for region in d.vector_fill:
            r, g, b, a = region.color
            color = paint("fill", f"#{r:02x}{g:02x}{b:02x}{a:02x}")
            out.append(f'<path {color} d="{" ".join(path_data(region.rings, places))}"/>\n')
        out.append("</g>\n")
    for layer in d.layers:
        if layer.styled is not None:
            out.extend(_styled_layer(layer.name, layer.stroke, layer.styled, places, prefix))
            continue
        out.append(_layer_open(layer.name, _stroke_attrs(layer.stroke, places), prefix))
        out.extend(_layer_paths(layer, places))
        out.append("</g>\n")
    return out


def _layer_open(name: str, attrs: str, prefix: str = "") -> str:
    label = quoteattr(name)
    return (f"<g id={quoteattr(prefix + name)} inkscape:groupmode=\"layer\" inkscape:label={label}"
            + (f" {attrs}" if attrs else "") + ">\n")


def _stroke_attrs(s: Stroke, places: int = DECIMALS) -> str:
    attrs = (f'fill="none" {paint("stroke", s.color)} stroke-width="{num(s.width, places)}" '
             'stroke-linecap="round" stroke-linejoin="round"')
    if s.dash > 0:
        attrs += f' stroke-dasharray="{num(s.dash, places)} {num(s.dash, places)}"'
    return attrs


def _styled_layer(name: str, stroke: Stroke, styled: Styled, places: int = DECIMALS, prefix: str = "") -> list[str]:
    """Constant widths as strokes with the style's caps, variable widths as filled outlines
    (dashes and sketch passes are separate paths either way)."""
    hexes = hex8(stroke.color)  # the style's opacity times the color's alpha, per path
    color = f"#{hexes[:6]}{round(int(hexes[6:], 16) * styled.opacity):02x}"
    if styled.constant:
        attrs = (f'fill="none" {paint("stroke", color)} stroke-width="{num(stroke.width, places)}" '
                 f'stroke-linecap="{styled.caps}" stroke-linejoin="round"')
        paths = path_data(styled.lines, places)
    else:
        attrs = f'stroke="none" {paint("fill", color)} fill-rule="nonzero"'
        paths = path_data(styled.outlines, places)
    return [_layer_open(name, attrs, prefix), *(f'<path d="{d}"/>\n' for d in paths), "</g>\n"]


def _layer_paths(layer: LineLayer, places: int = DECIMALS) -> list[str]:
    lines = [f'<path d="{d}"/>\n' for d in path_data(layer.lines, places)]
    if layer.halo is None or len(layer.halo.lines) == 0:
        return lines
    s = layer.halo.stroke
    style = f'{paint("stroke", s.color)} stroke-width="{num(s.width, places)}"'
    halos = [f'<path {style} d="{d}"/>\n' for d in path_data(layer.halo.lines, places)]
    # Each line right after its own halo: order by (line, halo before line).
    key = np.concatenate([layer.halo.of_line * 2, np.arange(len(lines)) * 2 + 1])
    both = halos + lines
    return [both[i] for i in np.argsort(key, kind="stable")]


def paint(prop: str, color: str) -> str:
    """``fill``/``stroke`` colour and opacity: SVG 1.1 has no #rrggbbaa."""
    hexes = hex8(color)
    attrs = f'{prop}="#{hexes[:6]}"'
    if hexes[6:] != "ff":
        attrs += f' {prop}-opacity="{num(int(hexes[6:], 16) / 255, 3)}"'
    return attrs


def num(x: float, decimals: int = DECIMALS) -> str:
    text = f"{round(float(x), decimals) + 0.0:.{decimals}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text


def path_data(lines: Polylines, places: int = DECIMALS) -> list[str]:
    """One SVG path ``d`` per polyline: ``M x y L x y ...`` (``Z`` instead of a closed
    loop's repeated last point), coordinates to ``places`` decimals."""
    if len(lines) == 0:
        return []
    xy = np.round(lines.points[:, :2], places) + 0.0  # + 0.0: no "-0"
    # each number as "%.{places}f" without trailing zeros: Python's formatting per float,
    # as np.char.mod does it, without numpy's string arrays (a third faster)
    fmt = f"%.{places}f"
    text = iter([(fmt % v).rstrip("0").rstrip(".") for v in xy.ravel().tolist()])
    pairs = [x + " " + y for x, y in zip(text, text, strict=True)]
    out = []
    for a, b, closed in zip(lines.offsets[:-1].tolist(), lines.offsets[1:].tolist(),
                            lines.closed.tolist(), strict=True):
        rest = pairs[a + 1:b - 1 if closed else b]
        out.append("M" + pairs[a] + ("L" + "L".join(rest) if rest else "") + ("Z" if closed else ""))
    return out

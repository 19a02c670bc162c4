"""SVG sheet: many drawings in one SVG, one ``<g id="view-<name>">`` per view, translated to
its tile, the view's fill and line layers inside it (their ids prefixed ``view-<name>-``,
their Inkscape labels kept), one background under all, names as ``<text>`` labels."""

from __future__ import annotations

from xml.sax.saxutils import escape, quoteattr

from renderer.sheet.layout import SheetLayout
from renderer.sheet.raster import label_color
from renderer.vector.svg import Drawing, background_rect, drawing_layers, paint, svg_head


def write_sheet_svg(drawings: list[Drawing], layout: SheetLayout, *, title: str, metadata: str,
                    background: str, title_block: str | None = None) -> bytes:
    """The sheet; ``title_block``: the text of the band under the views (``layout.footer``)."""
    out = svg_head(layout.width, layout.height, title, metadata)
    if background != "transparent":
        out.append(background_rect(layout.width, layout.height, background))
    for tile, drawing in zip(layout.tiles, drawings, strict=True):
        gid = f"view-{tile.name}"
        out.append(f'<g id={quoteattr(gid)} inkscape:groupmode="layer" inkscape:label={quoteattr(gid)} '
                   f'transform="translate({tile.x} {tile.y})">\n')
        out.extend(drawing_layers(drawing, prefix=gid + "-"))
        if layout.label:
            out.append(f'<text x="{tile.width / 2:g}" y="{tile.height + layout.label / 2:g}" '
                       f'{paint("fill", label_color(background))} font-family="sans-serif" font-size="12" '
                       f'text-anchor="middle" dominant-baseline="central">{escape(tile.name)}</text>\n')
        out.append("</g>\n")
    if layout.footer and title_block:
        top, ink = layout.height - layout.footer, paint("stroke", label_color(background))
        out.append(f'<g id="title-block" inkscape:groupmode="layer" inkscape:label="title-block">\n'
                   f'<rect x="0.5" y="{top + 0.5:g}" width="{layout.width - 1}" height="{layout.footer - 1}" '
                   f'fill="none" {ink} stroke-width="1"/>\n'
                   f'<text x="8" y="{top + layout.footer / 2:g}" {paint("fill", label_color(background))} '
                   f'font-family="sans-serif" font-size="12" dominant-baseline="central">{escape(title_block)}</text>\n'
                   "</g>\n")
    out.append("</svg>\n")
    return "".join(out).encode("utf-8")

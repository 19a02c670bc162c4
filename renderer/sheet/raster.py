"""A raster sheet: every view's image copied into its tile, background between, labels."""

from __future__ import annotations

import numpy as np
from PIL import Image as PILImage
from PIL import ImageDraw, ImageFont

from renderer.sheet.layout import SheetLayout
from renderer.style import hex8, rgba
from renderer.types import Image

_LABEL_SIZE = 12  # font pixels


def background_u8(background: str) -> np.ndarray:
    """(4,) uint8 RGBA of the request's background; ``transparent`` is (0, 0, 0, 0), as a
    transparent render's unpremultiplied empty pixels are."""
    if background == "transparent":
        return np.zeros(4, np.uint8)
    h = hex8(background)
    return np.array([int(h[i:i + 2], 16) for i in range(0, 8, 2)], np.uint8)


def label_color(background: str) -> str:
    """Black on light (and transparent) backgrounds, white on dark (Rec. 709 luminance)."""
    if background == "transparent":
        return "#000000"
    r, g, b, _ = rgba(background)
    return "#000000" if 0.2126 * r + 0.7152 * g + 0.0722 * b > 0.5 else "#ffffff"


def compose(images: list[Image], layout: SheetLayout, background: str, *, title: str | None = None) -> Image:
    """(H, W, 4) uint8 sheet: ``images[i]`` (each (h, w, 4) uint8) at ``layout.tiles[i]``,
    pixel for pixel; the rest is the background; names in the label bands if any, ``title``
    in the title block (``layout.footer``) if any."""
    # one RGBA pixel = one uint32: a fill and row copies of whole words are ~10x faster
    # than numpy's byte-wise (h, w, 4) broadcasting on a 1536² sheet
    words = np.empty((layout.height, layout.width), np.uint32)
    words.fill(background_u8(background).view(np.uint32)[0])
    for tile, image in zip(layout.tiles, images, strict=True):
        words[tile.y:tile.y + tile.height, tile.x:tile.x + tile.width] = np.ascontiguousarray(image).view(np.uint32)[..., 0]
    sheet = words.view(np.uint8).reshape(layout.height, layout.width, 4)
    if layout.label or (layout.footer and title):
        sheet = _labels(sheet, layout, label_color(background), title)
    return sheet


def _labels(sheet: Image, layout: SheetLayout, color: str, title: str | None) -> Image:
    picture = PILImage.fromarray(sheet, "RGBA")
    draw = ImageDraw.Draw(picture)
    font = ImageFont.load_default(size=_LABEL_SIZE)
    for tile in layout.tiles if layout.label else ():
        middle = (tile.x + tile.width / 2, tile.y + tile.height + layout.label / 2)
        draw.text(middle, tile.name, fill=color, font=font, anchor="mm")
    if layout.footer and title:
        top = layout.height - layout.footer
        draw.rectangle((0, top, layout.width - 1, layout.height - 1), outline=color, width=1)
        draw.text((8, top + layout.footer / 2), title, fill=color, font=font, anchor="lm")
    return np.asarray(picture).copy()

"""What a render returns: the raster image (made on demand for an SVG), its provenance and
the vector drawing; and the straight-alpha conversion of a transparent frame."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from renderer.errors import RenderError
from renderer.gl.context import CurrentContext
from renderer.provenance import provenance_json
from renderer.raster.png import encode_png
from renderer.types import Image
from renderer.vector.svg import Drawing, write_svg


class RenderResult:
    """One render: the raster ``image``, its ``provenance`` and, for ``output.format = svg``,
    the vector ``drawing``. An SVG render makes its raster image only when asked for it, in
    its renderer's context (made current for the call, the caller's restored after)."""

    def __init__(self, current: CurrentContext, image: Image | Callable[[], Image],
                 provenance: dict[str, Any], drawing: Drawing | None = None) -> None:
        self.current = current
        self._image = image
        self.provenance = provenance
        self.drawing = drawing

    @property
    def image(self) -> Image:
        """(h, w, 4) uint8 RGBA, row 0 the top, straight (not premultiplied) alpha."""
        if callable(self._image):
            with self.current:
                self._image = self._image()
        return self._image

    def png(self, *, level: int = 1) -> bytes:
        return encode_png(self.image, text={"inkmesh": provenance_json(self.provenance)}, level=level)

    def svg(self) -> bytes:
        if self.drawing is None:
            raise RenderError("this render has no vector drawing; request output.format 'svg'")
        return write_svg(self.drawing)

    @property
    def headers(self) -> dict[str, str]:
        """Response headers that belong to the bytes: none for one view."""
        return {}

    def encode(self, *, level: int = 1) -> tuple[bytes, str]:
        """The bytes the request's ``output.format`` asks for, and their media type."""
        if self.provenance["request"]["output"]["format"] == "svg":
            return self.svg(), "image/svg+xml"
        return self.png(level=level), "image/png"


def unpremultiply(image: Image) -> Image:
    """RGB / alpha where 0 < alpha < 255 (blending over a transparent clear premultiplies)."""
    a = image[..., 3]
    if not ((a > 0) & (a < 255)).any():  # nothing partly covered (unantialiased layers): the same, cheaper
        out = image.copy()
        out[a == 0] = 0
        return out
    alpha = image[..., 3:4].astype(np.float32)
    rgb = image[..., :3].astype(np.float32)
    safe = np.where(alpha > 0, alpha, 1.0)
    out = np.where(alpha > 0, np.clip(rgb * 255.0 / safe + 0.5, 0, 255), 0)
    return np.concatenate([out.astype(np.uint8), image[..., 3:4]], axis=-1)

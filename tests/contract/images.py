"""Byte-level checks of rendered images, shared by the client tests."""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SVG_NS = "{http://www.w3.org/2000/svg}"


def png_size(data: bytes) -> tuple[int, int]:
    """(width, height) in pixels from a PNG's IHDR chunk; asserts the signature."""
    assert data[:8] == PNG_SIGNATURE, data[:16]
    assert data[12:16] == b"IHDR", data[8:32]
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def svg_size(data: bytes) -> tuple[float, float]:
    """(width, height) of an SVG document whose root element is ``<svg>``."""
    root = ET.fromstring(data)
    assert root.tag == SVG_NS + "svg", root.tag
    return float(root.attrib["width"].removesuffix("px")), float(root.attrib["height"].removesuffix("px"))

"""RGBA frames -> PNG bytes, and the tEXt chunks back out of a PNG.

The encoder is libpng inside ``imagecodecs`` (``imagecodecs.png_encode``). Every row
uses the Up filter: on flat toon fills and ink lines it is as small as the adaptive
filter choice at a third of its cost, and unlike no filter at all it keeps smooth
gradients small (see ``bench/png_encoders.py``). tEXt chunks are spliced in after IHDR,
since the encoder writes none itself. Output depends only on the arguments: no
timestamps, no gamma or colour chunks, chunks in a fixed order.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Mapping

import imagecodecs
import numpy as np

from renderer.types import Image

__all__ = ["encode_png", "read_png_text"]

_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_IHDR_END = len(_SIGNATURE) + 4 + 4 + 13 + 4  # signature, then length, type, 13 bytes, CRC
_LEVELS = range(0, 10)


def encode_png(rgba: Image, *, text: Mapping[str, str] | None = None, level: int = 1) -> bytes:
    """Encode a frame as an 8-bit RGBA PNG (colour type 6, straight alpha).

    Parameters
    ----------
    rgba : (h, w, 4) uint8, C-contiguous
        RGBA, row 0 the top, alpha not premultiplied. RGB under alpha 0 is kept as is.
    text : mapping of str to str, optional
        Each entry becomes one tEXt chunk, in the mapping's order, between IHDR and
        the first IDAT. Keys are PNG keywords: 1-79 printable Latin-1 characters, no
        leading, trailing or double spaces. Values are Latin-1 text without NUL (JSON
        from ``json.dumps`` is ASCII, hence fine).
    level : int, default 1
        zlib compression level of the image data, 0-9: speed against size. On a
        1024x1024 render-like frame (2-core x86 host): 0 stores (~3 ms, 4.2 MB),
        1-3 run zlib's fast matcher (~7 ms, ~80 KB), 4-6 its lazy one (~13-15 ms,
        ~59 KB), 9 the slowest (~70 ms, ~55 KB). Pillow's own level 1 takes ~22 ms.

    Returns
    -------
    bytes
        The PNG file.

    Raises
    ------
    ValueError
        ``rgba`` is not a non-empty C-contiguous (h, w, 4) uint8 array, ``level`` is
        not an int in 0-9, or a text keyword or value cannot go into a tEXt chunk.
    """
    _check_image(rgba)
    if isinstance(level, bool) or not isinstance(level, int) or level not in _LEVELS:
        raise ValueError(f"level must be an int from 0 (fastest) to 9 (smallest), got {level!r}")
    chunks = b"".join(_text_chunk(k, v) for k, v in (text or {}).items())
    png = bytes(imagecodecs.png_encode(rgba, level=level, filter=imagecodecs.PNG.FILTER.UP))
    if not png.startswith(_SIGNATURE + b"\x00\x00\x00\x0dIHDR"):
        raise AssertionError("imagecodecs.png_encode did not start with a PNG IHDR chunk")
    return png[:_IHDR_END] + chunks + png[_IHDR_END:]


def read_png_text(data: bytes) -> dict[str, str]:
    """The tEXt chunks of a PNG file, keyword -> text (a repeated keyword: the last wins).

    Parameters
    ----------
    data : bytes
        A whole PNG file. Chunks are walked up to IEND; only tEXt chunks are decoded
        and CRC-checked (zTXt and iTXt are not read).

    Returns
    -------
    dict of str to str
        In file order, both sides decoded as Latin-1.

    Raises
    ------
    ValueError
        ``data`` has no PNG signature, a chunk runs past the end, a tEXt chunk has no
        NUL separator or a wrong CRC.
    """
    view = memoryview(data)
    if bytes(view[:8]) != _SIGNATURE:
        raise ValueError("not a PNG file: the 8-byte PNG signature is missing")
    out: dict[str, str] = {}
    pos = len(_SIGNATURE)
    while pos + 12 <= len(view):
        (length,) = struct.unpack_from(">I", view, pos)
        kind = bytes(view[pos + 4 : pos + 8])
        end = pos + 12 + length
        if end > len(view):
            raise ValueError(f"truncated PNG: chunk {kind!r} at byte {pos} runs past the end")
        if kind == b"tEXt":
            body = bytes(view[pos + 8 : end - 4])
            (crc,) = struct.unpack_from(">I", view, end - 4)
            if zlib.crc32(kind + body) != crc:
                raise ValueError(f"corrupt PNG: bad CRC on the tEXt chunk at byte {pos}")
            keyword, sep, value = body.partition(b"\x00")
            if not sep:
                raise ValueError(f"corrupt PNG: tEXt chunk at byte {pos} has no NUL separator")
            out[keyword.decode("latin-1")] = value.decode("latin-1")
        if kind == b"IEND":
            return out
        pos = end
    raise ValueError("truncated PNG: no IEND chunk")


def _check_image(rgba: Image) -> None:
    """Raise ValueError unless ``rgba`` is a non-empty C-contiguous (h, w, 4) uint8 array."""
    if not isinstance(rgba, np.ndarray):
        raise ValueError(f"rgba must be a numpy array, got {type(rgba).__name__}")
    if rgba.ndim != 3 or rgba.shape[2] != 4:
        raise ValueError(f"rgba must have shape (h, w, 4), got {rgba.shape}")
    if rgba.dtype != np.uint8:
        raise ValueError(f"rgba must be uint8, got {rgba.dtype}; scale and cast first")
    if rgba.shape[0] == 0 or rgba.shape[1] == 0:
        raise ValueError(f"rgba must have at least one pixel, got shape {rgba.shape}")
    if not rgba.flags.c_contiguous:
        raise ValueError("rgba must be C-contiguous; pass np.ascontiguousarray(rgba)")


def _text_chunk(keyword: str, value: str) -> bytes:
    """One tEXt chunk: keyword, NUL, text, both Latin-1 (PNG spec 11.3.4.3)."""
    if not isinstance(keyword, str) or not isinstance(value, str):
        raise ValueError(
            f"text keys and values must be str, got {type(keyword).__name__}"
            f" -> {type(value).__name__}"
        )
    ok_chars = all(" " <= c <= "~" or "\xa1" <= c <= "\xff" for c in keyword)
    if not (1 <= len(keyword) <= 79 and ok_chars) or keyword != keyword.strip() or "  " in keyword:
        raise ValueError(
            f"text keyword {keyword!r} is not a PNG keyword: 1-79 printable Latin-1"
            " characters, no leading, trailing or double spaces"
        )
    try:
        body = keyword.encode("latin-1") + b"\x00" + value.encode("latin-1")
    except UnicodeEncodeError as exc:
        raise ValueError(
            f"text value for {keyword!r} is not Latin-1 (character {exc.object[exc.start]!r});"
            " encode it as ASCII, e.g. json.dumps(..., ensure_ascii=True)"
        ) from None
    if "\x00" in value:
        raise ValueError(f"text value for {keyword!r} contains a NUL character")
    crc = zlib.crc32(b"tEXt" + body)
    return struct.pack(">I", len(body)) + b"tEXt" + body + struct.pack(">I", crc)

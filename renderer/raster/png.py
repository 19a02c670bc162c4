"""RGBA frames -> PNG bytes, and the tEXt chunks back out of a PNG.

The image data is every scanline Up-filtered (numpy) and deflated by zlib-ng
(``imagecodecs.zlibng_encode``); the file around it is four kinds of chunk: IHDR, the
tEXt chunks, one IDAT, IEND. The Up filter is as small as libpng's adaptive filter choice
on flat toon fills and ink lines at a third of its cost, and unlike no filter keeps smooth
gradients small; zlib-ng's level 1 is ~5x faster than zlib's on these frames, which is
what brings the encode under half a small scene's render (see ``bench/png_encoders.py``;
libpng via ``imagecodecs.png_encode`` took 7.6 ms on fandisk at 1024², this 1.7 ms).
Output depends only on the arguments: no timestamps, no gamma or colour chunks, chunks in
a fixed order.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Mapping

import imagecodecs
import numpy as np
from numpy.typing import NDArray

from renderer.types import Image

__all__ = ["encode_png", "read_png_text"]

_SIGNATURE = b"\x89PNG\r\n\x1a\n"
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
        zlib-ng compression level of the image data, 0-9: speed against size. On 1024x1024
        renders (2-core x86 host, llvmpipe box): 0 stores (4 MB); 1 ~2.1 ms (fandisk 81 KB,
        bunny 125 KB); 3 ~2.2-3.2 ms (45 / 84 KB); 6 ~4-7 ms (44 / 79 KB); 9 ~50-90 ms.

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
    h, w, _ = rgba.shape
    header = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)  # 8-bit RGBA, deflate, no interlace
    text_chunks = b"".join(_text_chunk(k, v) for k, v in (text or {}).items())
    idat = imagecodecs.zlibng_encode(_up_filtered(rgba).tobytes(), level=level)
    return (_SIGNATURE + _chunk(b"IHDR", header) + text_chunks + _chunk(b"IDAT", bytes(idat))
            + _chunk(b"IEND", b""))


def _up_filtered(rgba: Image) -> NDArray[np.uint8]:
    """(h, 1 + 4w) uint8: each scanline as PNG filter type 2 (Up) bytes, the first row raw-up
    from zero (PNG spec 9.2: Up(x) = Raw(x) - Prior(x) mod 256)."""
    h, w, _ = rgba.shape
    rows = rgba.reshape(h, w * 4)
    out = np.empty((h, w * 4 + 1), dtype=np.uint8)
    out[:, 0] = 2
    out[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=out[1:, 1:])  # uint8 arithmetic wraps mod 256
    return out


def _chunk(kind: bytes, body: bytes) -> bytes:
    """One PNG chunk: length, type, data, CRC-32 of type and data."""
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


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
    return _chunk(b"tEXt", body)

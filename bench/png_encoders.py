"""Compare PNG encoders on render-like and noisy RGBA frames.

Run as ``.venv/bin/python bench/png_encoders.py [--size N] [--runs R]``. Prints, per
image and encoder, the median encode time (ms) over ``runs`` runs, the output size
(bytes) and whether Pillow decodes it back to the exact RGBA pixels. Encoders whose
package is not installed are listed as skipped, so the script runs in any venv.

The hand-assembled rows (``filter + deflate``) are reference points for what the
deflate step alone costs; inkmesh does not ship a hand-rolled encoder.
"""

from __future__ import annotations

import argparse
import io
import statistics
import struct
import sys
import time
import zlib
from collections.abc import Callable
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from PIL import Image as PILImage

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

Image = NDArray[np.uint8]  # (h, w, 4) RGBA, row 0 is the top
Encoder = Callable[[Image], bytes]


# --------------------------------------------------------------------------- images


def render_like(size: int, *, opaque: bool) -> Image:
    """A toon-shaded disc with antialiased black lines, like a bare inkmesh frame.

    Parameters
    ----------
    size : int
        Width and height in pixels.
    opaque : bool
        White opaque background if true, else fully transparent (0, 0, 0, 0).

    Returns
    -------
    (size, size, 4) uint8 RGBA: a disc of radius 0.4·size in 3 flat tone bands
    (n·l thresholds of a sphere lit from the upper left), a 2 px antialiased outline,
    a few antialiased crease-like lines, straight-alpha coverage at the edges.
    """
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32) + 0.5
    c, r = size / 2.0, 0.4 * size
    x, y = (xx - c) / r, (yy - c) / r
    d = np.sqrt(x * x + y * y)
    disc = np.clip((1.0 - d) * r + 0.5, 0.0, 1.0)  # 1-pixel antialiased rim
    z = np.sqrt(np.clip(1.0 - d * d, 0.0, 1.0))
    ndotl = (-0.5 * x - 0.5 * y + 0.707 * z) / np.sqrt(0.5 + 0.5 + 0.5)
    tones = np.array([[70, 90, 160], [120, 150, 220], [200, 215, 250]], np.float32)
    band = np.digitize(ndotl, [0.2, 0.6])  # toon ramp: 3 flat bands
    rgb = tones[band]

    # ink coverage: outline |d - 1|·r < 1 px, plus lines a·x + b·y = c at 1.5 px width
    ink = np.clip(1.5 - np.abs(d - 1.0) * r, 0.0, 1.0)
    for a, b, off in [(1.0, 0.3, 0.1), (-0.4, 1.0, -0.2), (0.7, -0.7, 0.5), (0.0, 1.0, 0.6)]:
        dist = np.abs(a * x + b * y - off) / np.hypot(a, b) * r
        ink = np.maximum(ink, np.clip(1.25 - dist, 0.0, 1.0) * (d < 1.1))
    rgb = rgb * (1.0 - ink[..., None])  # black ink over the fill

    if opaque:
        bg = np.float32(255.0)
        rgb = rgb * np.maximum(disc, ink)[..., None] + bg * (1 - np.maximum(disc, ink))[..., None]
        alpha = np.full_like(disc, 255.0)
    else:
        cov = np.maximum(disc, ink)
        rgb = np.where(cov[..., None] > 0, rgb, 0.0)  # transparent pixels are (0, 0, 0, 0)
        alpha = cov * 255.0
    out = np.concatenate([rgb, alpha[..., None]], axis=2)
    return np.ascontiguousarray(np.rint(out).astype(np.uint8))


def gradient(size: int) -> Image:
    """(size, size, 4) uint8 opaque smooth RGB ramps: what an unfiltered PNG handles worst."""
    t = np.linspace(0.0, 1.0, size, dtype=np.float32)
    x, y = np.meshgrid(t, t)
    rgb = np.stack([x * 255, y * 255, (x + y) * 127.5, np.full_like(x, 255)], axis=2)
    return np.rint(rgb).astype(np.uint8)


def noise(size: int) -> Image:
    """(size, size, 4) uint8 uniform random RGBA, seed 0: the incompressible worst case."""
    return np.random.default_rng(0).integers(0, 256, (size, size, 4), dtype=np.uint8)


# ------------------------------------------------------------------------- encoders


def pillow(level: int) -> Encoder:
    """Pillow's libpng-free encoder (zlib, adaptive filters) at ``compress_level``."""

    def enc(im: Image) -> bytes:
        buf = io.BytesIO()
        PILImage.fromarray(im, "RGBA").save(buf, format="PNG", compress_level=level)
        return buf.getvalue()

    return enc


def _chunk(kind: bytes, data: bytes) -> bytes:
    """One PNG chunk: length, type, data, CRC-32 of type + data."""
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def _sub_filtered(im: Image) -> bytes:
    """(h, w, 4) uint8 -> filter-type-1 (Sub) scanlines, each prefixed by byte 1."""
    h, w, _ = im.shape
    sub = im.copy()
    sub[:, 1:] -= im[:, :-1]  # Sub: x - left, mod 256
    rows = np.empty((h, 1 + 4 * w), np.uint8)
    rows[:, 0] = 1
    rows[:, 1:] = sub.reshape(h, -1)
    return rows.tobytes()


def hand(compress: Callable[[bytes], bytes]) -> Encoder:
    """Sub-filter with numpy, zlib-stream ``compress``, assemble IHDR/IDAT/IEND."""

    def enc(im: Image) -> bytes:
        h, w, _ = im.shape
        ihdr = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)
        return (
            b"\x89PNG\r\n\x1a\n"
            + _chunk(b"IHDR", ihdr)
            + _chunk(b"IDAT", compress(_sub_filtered(im)))
            + _chunk(b"IEND", b"")
        )

    return enc


def candidates() -> dict[str, Encoder | str]:
    """Encoder name -> encode function, or -> the reason it is skipped."""
    out: dict[str, Encoder | str] = {}
    for lvl in (0, 1, 6):
        out[f"pillow level={lvl}"] = pillow(lvl)
    try:
        import imagecodecs as ic

        def ic_png(level: int, **kw: int) -> Encoder:
            return lambda im: bytes(ic.png_encode(im, level=level, **kw))

        def ic_spng(level: int) -> Encoder:
            return lambda im: bytes(ic.spng_encode(im, level=level))

        up, none, sub, rle = ic.PNG.FILTER.UP, ic.PNG.FILTER.NONE, ic.PNG.FILTER.SUB, 3
        for lvl in (1, 6):
            out[f"imagecodecs png_encode level={lvl}"] = ic_png(lvl)
        out["imagecodecs png_encode level=1 RLE Sub"] = ic_png(1, strategy=rle, filter=sub)
        out["imagecodecs png_encode level=1 None"] = ic_png(1, filter=none)
        for lvl in (0, 1, 3, 4, 6, 9):
            out[f"imagecodecs png_encode level={lvl} Up"] = ic_png(lvl, filter=up)
        for lvl in (1, 6):
            out[f"imagecodecs spng_encode level={lvl}"] = ic_spng(lvl)
    except ImportError:
        out["imagecodecs"] = "not installed"
    try:
        import fpng  # type: ignore[import-untyped]

        out["fpng (py-fpng-nb)"] = lambda im: bytes(fpng.from_ndarray(im))
    except ImportError:
        out["fpng"] = "not installed"
    try:
        import fpng_py  # type: ignore[import-untyped]

        def fpng_py_enc(flags: int) -> Encoder:
            def enc(im: Image) -> bytes:
                h, w, c = im.shape
                return bytes(fpng_py.fpng_encode_image_to_memory(im.tobytes(), w, h, c, flags))

            return enc

        out["fpng-py"] = fpng_py_enc(0)
        out["fpng-py SLOWER"] = fpng_py_enc(1)
    except ImportError:
        out["fpng-py"] = "not installed"
    try:
        import cv2

        params = [cv2.IMWRITE_PNG_COMPRESSION, 1, cv2.IMWRITE_PNG_STRATEGY, 3]

        def cv2_enc(im: Image) -> bytes:
            ok, buf = cv2.imencode(".png", cv2.cvtColor(im, cv2.COLOR_RGBA2BGRA), params)
            return buf.tobytes()

        out["opencv level=1 RLE (+RGBA->BGRA)"] = cv2_enc
    except ImportError:
        out["opencv"] = "not installed"
    out["hand: Sub + stdlib zlib 1"] = hand(lambda b: zlib.compress(b, 1))
    try:
        from zlib_ng import zlib_ng

        out["hand: Sub + zlib-ng 1"] = hand(lambda b: zlib_ng.compress(b, 1))
    except ImportError:
        out["hand: zlib-ng"] = "not installed"
    try:
        from isal import isal_zlib

        out["hand: Sub + isal 1"] = hand(lambda b: isal_zlib.compress(b, 1))
    except ImportError:
        out["hand: isal"] = "not installed"
    try:
        import deflate

        out["hand: Sub + libdeflate 1"] = hand(lambda b: bytes(deflate.zlib_compress(b, 1)))
    except ImportError:
        out["hand: libdeflate"] = "not installed"
    try:
        from renderer.raster.png import encode_png

        out["inkmesh encode_png level=1 (default)"] = lambda im: encode_png(im)
    except ImportError:
        out["inkmesh encode_png"] = "not importable"
    return out


# ---------------------------------------------------------------------------- timing


def roundtrips(data: bytes, im: Image) -> bool:
    """True if Pillow decodes ``data`` as mode RGBA with exactly the pixels of ``im``."""
    with PILImage.open(io.BytesIO(data)) as dec:
        return dec.mode == "RGBA" and np.array_equal(np.asarray(dec), im)


def median_ms(enc: Encoder, im: Image, runs: int) -> tuple[float, bytes]:
    """Median wall time (ms) of ``runs`` encodes after one warm-up, and the output."""
    out = enc(im)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        out = enc(im)
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times), out


def main() -> None:
    """Print one table per test image."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--runs", type=int, default=9)
    args = ap.parse_args()
    images = {
        "render-like, transparent background": render_like(args.size, opaque=False),
        "render-like, opaque white background": render_like(args.size, opaque=True),
        "smooth gradient (not inkmesh-like; filter stress)": gradient(args.size),
        "noise (worst case)": noise(args.size),
    }
    encs = candidates()
    for title, im in images.items():
        print(f"\n## {title}: {im.shape[1]}x{im.shape[0]} RGBA, {im.nbytes} raw bytes")
        print(f"| {'encoder':<40} | {'median ms':>9} | {'bytes':>10} | exact |")
        print(f"|{'-' * 42}|{'-' * 11}|{'-' * 12}|-------|")
        for name, enc in encs.items():
            if isinstance(enc, str):
                print(f"| {name:<40} | {'-':>9} | {'-':>10} | {enc} |")
                continue
            ms, data = median_ms(enc, im, args.runs)
            ok = "yes" if roundtrips(data, im) else "NO"
            print(f"| {name:<40} | {ms:9.1f} | {len(data):10d} | {ok:<5} |")


if __name__ == "__main__":
    main()

"""renderer.raster.png: exact RGBA round trips, tEXt chunks, input checks, determinism."""

from __future__ import annotations

import io
import json
import struct
import zlib

import numpy as np
import pytest
from PIL import Image as PILImage

from renderer.raster.png import encode_png, read_png_text
from renderer.types import Image


def _frame(h: int = 96, w: int = 128) -> Image:
    """(h, w, 4) uint8: a flat disc with a ramp band and a line, transparent outside.

    Pixels outside the disc have alpha 0 but non-zero, varied RGB, so a round trip that
    premultiplies or zeroes transparent pixels fails.
    """
    yy, xx = np.mgrid[0:h, 0:w]
    rng = np.random.default_rng(7)
    im = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    inside = (xx - w / 2) ** 2 + (yy - h / 2) ** 2 < (0.4 * min(h, w)) ** 2
    im[inside] = (120, 150, 220, 255)
    im[inside & (yy < h / 2)] = (200, 215, 250, 255)
    im[np.abs(xx - yy) < 2, 3] = 128  # half-covered ink
    im[~inside, 3] = 0
    return im


def _decode(data: bytes) -> PILImage.Image:
    img = PILImage.open(io.BytesIO(data))
    img.load()
    return img


def _chunk_types(data: bytes) -> list[bytes]:
    pos, kinds = 8, []
    while pos < len(data):
        (length,) = struct.unpack_from(">I", data, pos)
        kinds.append(data[pos + 4 : pos + 8])
        pos += 12 + length
    return kinds


@pytest.mark.parametrize("level", [0, 1, 6, 9])
def test_round_trip_is_exact_rgba_including_transparent_pixels(level: int) -> None:
    im = _frame()
    img = _decode(encode_png(im, level=level))
    assert img.mode == "RGBA"
    assert img.size == (128, 96)
    out = np.asarray(img)
    assert np.array_equal(out, im)
    assert (out[..., 3] == 0).sum() > 1000 and out[out[..., 3] == 0, :3].any()


def test_single_pixel_round_trips() -> None:
    im = np.array([[[1, 2, 3, 0]]], dtype=np.uint8)
    assert np.array_equal(np.asarray(_decode(encode_png(im))), im)


def test_higher_level_is_not_larger_on_a_flat_frame() -> None:
    im = _frame(256, 256)
    im[..., 3] = np.where(im[..., 3] == 0, 0, 255)
    im[im[..., 3] == 0] = 0
    assert len(encode_png(im, level=9)) <= len(encode_png(im, level=1)) < im.nbytes // 20


def test_text_chunk_with_5kb_json_is_read_by_pillow_and_read_png_text() -> None:
    meta = {"layers": [{"name": f"crease-{i}", "count": i * 7, "tone": 0.25} for i in range(120)]}
    payload = json.dumps(meta, sort_keys=True)
    assert 4500 < len(payload) < 6500
    data = encode_png(_frame(), text={"inkmesh": payload, "Software": "inkmesh 0.1.0"})
    img = _decode(data)
    assert isinstance(img, PILImage.Image) and hasattr(img, "text")
    assert img.text == {"inkmesh": payload, "Software": "inkmesh 0.1.0"}
    assert read_png_text(data) == {"inkmesh": payload, "Software": "inkmesh 0.1.0"}
    assert json.loads(read_png_text(data)["inkmesh"]) == meta


def test_text_chunks_sit_after_ihdr_before_the_first_idat_in_mapping_order() -> None:
    data = encode_png(_frame(), text={"b": "2", "a": "1"})
    kinds = _chunk_types(data)
    assert kinds[:3] == [b"IHDR", b"tEXt", b"tEXt"]
    assert kinds[3] == b"IDAT" and kinds[-1] == b"IEND"
    assert list(read_png_text(data)) == ["b", "a"]


def test_latin1_text_round_trips() -> None:
    data = encode_png(_frame(), text={"Comment": "café ÿ"})
    assert _decode(data).text == {"Comment": "café ÿ"}  # type: ignore[attr-defined]
    assert read_png_text(data) == {"Comment": "café ÿ"}


def test_no_text_gives_no_text_chunks() -> None:
    data = encode_png(_frame())
    assert b"tEXt" not in _chunk_types(data)
    assert read_png_text(data) == {}


def test_output_is_deterministic() -> None:
    im = _frame()
    text = {"inkmesh": json.dumps({"a": 1})}
    assert encode_png(im, text=text) == encode_png(im.copy(), text=dict(text))


@pytest.mark.parametrize(
    ("bad", "match"),
    [
        (np.zeros((4, 4, 3), np.uint8), r"shape \(h, w, 4\)"),
        (np.zeros((4, 4), np.uint8), r"shape \(h, w, 4\)"),
        (np.zeros((4, 4, 4), np.uint16), "must be uint8"),
        (np.zeros((4, 4, 4), np.float32), "must be uint8"),
        (np.zeros((0, 4, 4), np.uint8), "at least one pixel"),
        (np.zeros((4, 8, 4), np.uint8)[:, ::2], "C-contiguous"),
        (np.zeros((4, 4, 4), np.uint8).tolist(), "numpy array"),
    ],
)
def test_bad_image_raises_value_error(bad: object, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        encode_png(bad)  # type: ignore[arg-type]


@pytest.mark.parametrize("level", [-1, 10, True, 1.0])
def test_bad_level_raises_value_error(level: object) -> None:
    with pytest.raises(ValueError, match="level must be an int"):
        encode_png(_frame(), level=level)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ({"": "x"}, "not a PNG keyword"),
        ({"k" * 80: "x"}, "not a PNG keyword"),
        ({" lead": "x"}, "not a PNG keyword"),
        ({"two  spaces": "x"}, "not a PNG keyword"),
        ({"tab\there": "x"}, "not a PNG keyword"),
        ({"inkmesh": "snow \u2603"}, "not Latin-1"),
        ({"inkmesh": "a\x00b"}, "NUL"),
        ({"inkmesh": 5}, "must be str"),
    ],
)
def test_bad_text_raises_value_error(text: dict[str, str], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        encode_png(_frame(), text=text)


def test_read_png_text_rejects_non_png_and_truncated_and_corrupt_data() -> None:
    data = encode_png(_frame(), text={"inkmesh": "{}"})
    with pytest.raises(ValueError, match="signature"):
        read_png_text(b"GIF89a" + data)
    with pytest.raises(ValueError, match="truncated"):
        read_png_text(data[:60])
    with pytest.raises(ValueError, match="no IEND"):
        read_png_text(data[:-12])
    pos = data.index(b"tEXt")
    corrupt = data[: pos + 4] + b"X" + data[pos + 5 :]
    with pytest.raises(ValueError, match="bad CRC"):
        read_png_text(corrupt)


def test_read_png_text_rejects_text_chunk_without_nul() -> None:
    data = encode_png(_frame())
    body = b"no separator"
    crc = struct.pack(">I", zlib.crc32(b"tEXt" + body))
    bad = struct.pack(">I", len(body)) + b"tEXt" + body + crc
    with pytest.raises(ValueError, match="NUL separator"):
        read_png_text(data[:33] + bad + data[33:])

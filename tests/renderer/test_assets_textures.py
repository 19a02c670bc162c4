"""renderer.assets.textures: pixels decoded once on first use, as stored; the size limit."""

from __future__ import annotations

import io
import pickle
import threading

import numpy as np
import PIL.Image
import PIL.ImageFile
import pytest
from assetgen import checker, png

from renderer.assets import Sampler, Texture, Wrap
from renderer.assets.textures import MAX_TEXTURE_PIXELS
from renderer.errors import LimitExceeded, MeshError


def opened(data: bytes) -> PIL.Image.Image:
    return PIL.Image.open(io.BytesIO(data))


def test_size_is_known_before_decoding_and_pixels_come_as_stored(monkeypatch: pytest.MonkeyPatch) -> None:
    decodes: list[object] = []
    load = PIL.ImageFile.ImageFile.load

    def counting(self: PIL.ImageFile.ImageFile) -> object:
        decodes.append(self)
        return load(self)

    monkeypatch.setattr(PIL.ImageFile.ImageFile, "load", counting)
    texture = Texture.from_image(opened(png(checker(8))), "board.png", sampler=Sampler(wrap_s=Wrap.CLAMP_TO_EDGE))
    assert texture.size == (8, 8) and decodes == []  # only the header was read
    pixels = texture.pixels
    assert len(decodes) == 1
    assert pixels.shape == (8, 8, 4) and pixels.dtype == np.uint8 and not pixels.flags.writeable
    np.testing.assert_array_equal(pixels, checker(8))
    assert texture.pixels is pixels  # decoded once
    assert texture.sampler.wrap_s is Wrap.CLAMP_TO_EDGE


def test_any_pillow_mode_becomes_rgba() -> None:
    gray = PIL.Image.fromarray(np.full((2, 3), 77, np.uint8), "L")
    out = io.BytesIO()
    gray.save(out, format="PNG")
    pixels = Texture.from_image(opened(out.getvalue()), "gray.png").pixels
    assert pixels.shape == (2, 3, 4)
    np.testing.assert_array_equal(pixels[0, 0], [77, 77, 77, 255])


def test_threads_decode_one_texture_once() -> None:
    texture = Texture.from_image(opened(png(checker(64))), "board.png")
    seen: list[int] = []
    threads = [threading.Thread(target=lambda: seen.append(id(texture.pixels))) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(set(seen)) == 1


def test_a_broken_image_says_which_texture_when_decoded() -> None:
    data = png(checker(64))
    texture = Texture.from_image(opened(data[: len(data) // 2]), "half.png")
    with pytest.raises(MeshError, match="^texture 'half.png' could not be decoded"):
        texture.pixels  # noqa: B018


def test_a_texture_over_the_pixel_limit_is_refused() -> None:
    side = int(np.sqrt(MAX_TEXTURE_PIXELS)) + 1
    huge = PIL.Image.new("1", (side, side))  # 1 bit a pixel: cheap to make
    with pytest.raises(LimitExceeded, match=rf"^texture 'huge.png' is {side:,} x {side:,} pixels; the limit is"):
        Texture.from_image(huge, "huge.png")


def test_textures_pickle_with_their_pixels() -> None:
    texture = Texture.from_image(opened(png(checker(8))), "board.png")
    copy = pickle.loads(pickle.dumps(texture))
    np.testing.assert_array_equal(copy.pixels, checker(8))
    assert copy.size == (8, 8) and copy.name == "board.png"


def test_from_pixels_copies_and_freezes() -> None:
    pixels = checker(4)
    texture = Texture.from_pixels(pixels, "mem", uv_transform=np.diag([2.0, 2.0, 1.0]))
    pixels[:] = 0
    assert texture.pixels.max() == 255 and not texture.pixels.flags.writeable
    np.testing.assert_array_equal(texture.uv_transform, np.diag([2.0, 2.0, 1.0]))
    with pytest.raises(ValueError, match=r"must be \(h, w, 4\)"):
        Texture.from_pixels(np.zeros((2, 2, 3), np.uint8), "rgb")

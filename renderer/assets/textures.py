"""A texture as plain data: its pixels as stored (sRGB RGBA8), decoded on first use, with
the glTF sampler and texture transform that say how to read them.

Decoding waits until a renderer asks for :attr:`Texture.pixels`: parsing an upload reads only
the image header (format, size), so a textured model parses nearly as fast as a bare one.
"""

from __future__ import annotations

import enum
import threading
from dataclasses import dataclass, field

import numpy as np
import PIL.Image
from numpy.typing import NDArray

from renderer.errors import LimitExceeded, MeshError
from renderer.types import Image

UVTransform = NDArray[np.float64]  # (3, 3), acts on column vectors (u, v, 1)

MAX_TEXTURE_PIXELS = 8192 * 8192  # 256 MiB once decoded to RGBA8


class Wrap(enum.IntEnum):
    """How UVs outside [0, 1] read the texture; the values are the glTF (= GL) enums."""

    REPEAT = 10497
    CLAMP_TO_EDGE = 33071
    MIRRORED_REPEAT = 33648


class Filter(enum.IntEnum):
    """Texture filter; the values are the glTF (= GL) enums. Mipmap filters minify only."""

    NEAREST = 9728
    LINEAR = 9729
    NEAREST_MIPMAP_NEAREST = 9984
    LINEAR_MIPMAP_NEAREST = 9985
    NEAREST_MIPMAP_LINEAR = 9986
    LINEAR_MIPMAP_LINEAR = 9987


@dataclass(frozen=True)
class Sampler:
    """A glTF sampler; what a file leaves unsaid is REPEAT, LINEAR_MIPMAP_LINEAR, LINEAR."""

    wrap_s: Wrap = Wrap.REPEAT
    wrap_t: Wrap = Wrap.REPEAT
    min_filter: Filter = Filter.LINEAR_MIPMAP_LINEAR
    mag_filter: Filter = Filter.LINEAR


def identity_uv_transform() -> UVTransform:
    """(3, 3) float64 identity, read-only."""
    eye = np.eye(3)
    eye.flags.writeable = False
    return eye


class _LazyPixels:
    """An opened (not yet decoded) Pillow image, decoded once on first use by any thread.

    After decoding only the array is kept; pickling decodes and ships the array.
    """

    def __init__(self, image: PIL.Image.Image | None, name: str, pixels: Image | None = None) -> None:
        self._image = image
        self._name = name
        self._pixels = pixels
        self._lock = threading.Lock()

    def get(self) -> Image:
        with self._lock:
            if self._pixels is None:
                assert self._image is not None
                self._pixels = _decode(self._image, self._name)
                self._image = None
            return self._pixels

    def __reduce__(self) -> tuple[type[_LazyPixels], tuple[None, str, Image]]:
        return _LazyPixels, (None, self._name, self.get())


@dataclass(frozen=True, eq=False)
class Texture:
    """A base color texture: pixels, sampler and UV transform.

    Build one with :meth:`from_image` (decoded on first use) or :meth:`from_pixels`.

    Attributes
    ----------
    name : str
        The image's name or file name in the model, for messages and the mesh info.
    width, height : int
        Size in pixels, known without decoding.
    sampler : Sampler
        Wrap and filters (the glTF sampler; defaults for formats that have none).
    uv_transform : (3, 3) float64
        ``KHR_texture_transform`` as a matrix, read-only: the texture is read at
        ``(uv_transform @ (u, v, 1))[:2]``, in the UV convention of ``Mesh.corner_uv``
        (glTF's). Identity when the model has none.
    """

    name: str
    width: int
    height: int
    _source: _LazyPixels = field(repr=False)
    sampler: Sampler = Sampler()
    uv_transform: UVTransform = field(default_factory=identity_uv_transform, repr=False)

    @classmethod
    def from_image(
        cls,
        image: PIL.Image.Image,
        name: str,
        *,
        sampler: Sampler = Sampler(),
        uv_transform: UVTransform | None = None,
    ) -> Texture:
        """A Texture over an opened Pillow image, decoded on first use.

        Raises
        ------
        LimitExceeded
            The image has more than ``MAX_TEXTURE_PIXELS`` pixels.
        """
        width, height = image.size
        if width * height > MAX_TEXTURE_PIXELS:
            raise LimitExceeded(
                f"texture {name!r} is {width:,} x {height:,} pixels; the limit is "
                f"{MAX_TEXTURE_PIXELS:,} pixels (8192 x 8192): downscale the texture"
            )
        return cls(name, width, height, _LazyPixels(image, name), sampler, _read_only(uv_transform))

    @classmethod
    def from_pixels(
        cls,
        pixels: Image,
        name: str,
        *,
        sampler: Sampler = Sampler(),
        uv_transform: UVTransform | None = None,
    ) -> Texture:
        """A Texture over (h, w, 4) uint8 RGBA pixels in memory (copied, read-only)."""
        array = np.array(pixels, dtype=np.uint8)
        if array.ndim != 3 or array.shape[2] != 4:
            raise ValueError(f"texture pixels must be (h, w, 4), got {array.shape}")
        array.flags.writeable = False
        height, width = array.shape[:2]
        source = _LazyPixels(None, name, array)
        return cls(name, width, height, source, sampler, _read_only(uv_transform))

    @property
    def pixels(self) -> Image:
        """(h, w, 4) uint8 RGBA as stored in the file (sRGB), row 0 the top row; read-only.

        Decoded on first access. Raises MeshError when the image data is broken.
        """
        return self._source.get()

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels."""
        return self.width, self.height


def _read_only(matrix: UVTransform | None) -> UVTransform:
    """A read-only float64 copy of ``matrix``; identity for None."""
    if matrix is None:
        return identity_uv_transform()
    copy = np.array(matrix, dtype=np.float64).reshape(3, 3)
    copy.flags.writeable = False
    return copy


def _decode(image: PIL.Image.Image, name: str) -> Image:
    """(h, w, 4) uint8 RGBA from any Pillow mode (palette, gray, RGB, 16-bit), read-only."""
    try:
        rgba = image if image.mode == "RGBA" else image.convert("RGBA")
        pixels: Image = np.asarray(rgba, dtype=np.uint8)  # a read-only view of its own bytes
    except (OSError, ValueError, SyntaxError) as exc:  # Pillow's errors for broken data
        raise MeshError(f"texture {name!r} could not be decoded: {exc}") from exc
    return pixels

"""Render targets: an (optionally multisampled) framebuffer, its resolve, and readback."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Generic, Protocol, TypeVar

import moderngl
import numpy as np

from renderer.gl import raw
from renderer.lru import LRU
from renderer.types import Image


@dataclass(frozen=True)
class Sampling:
    """How ``antialias`` samples per pixel are obtained: MSAA samples × supersampling factor."""

    samples: int  # MSAA samples of the framebuffer (0 = none)
    scale: int  # supersampling: the framebuffer is scale × the output size per side

    @staticmethod
    def choose(antialias: int, max_samples: int) -> Sampling:
        if antialias <= 1:
            return Sampling(0, 1)
        if antialias <= max_samples:
            return Sampling(antialias, 1)
        # No MSAA with that many samples: a 2x2 supersample (4 samples per pixel).
        return Sampling(0, 2)


class RenderTarget:
    """Color (RGBA8) + depth/stencil (D24S8) framebuffer of ``size × sampling.scale`` pixels.

    moderngl makes no stencil buffers, so the depth-stencil buffer comes from ``gl/raw.py``;
    moderngl then sees a color-only framebuffer whose ``depth_mask`` we own. It is a texture
    (multisampled with the color), so passes can read the depth: ``depth_texture`` is its GL
    name (the line passes' occlusion tiles, :mod:`renderer.raster.passes.occlusion`),
    ``depth`` the same texture for moderngl, to sample once drawn
    (``renderer/raster/passes/back_faces.py``).
    """

    def __init__(self, ctx: moderngl.Context, width: int, height: int, sampling: Sampling) -> None:
        self.ctx = ctx
        self.output_size = (width, height)
        self.sampling = sampling
        self.size = (width * sampling.scale, height * sampling.scale)
        samples = sampling.samples
        self._color = ctx.renderbuffer(self.size, 4, samples=samples)
        self.fbo = ctx.framebuffer(color_attachments=[self._color])
        self.depth_texture = raw.create_depth_stencil_texture(*self.size, samples)
        raw.attach_depth_stencil(self.fbo.glo, self.depth_texture, samples)
        self.depth = ctx.external_texture(self.depth_texture, self.size, 1, samples, "f4")
        self.fbo.depth_mask = True
        self._resolve: moderngl.Framebuffer | None = None
        if samples:
            self._resolved_color = ctx.renderbuffer(self.size, 4)
            self._resolve = ctx.framebuffer(color_attachments=[self._resolved_color])

    def with_color(self, texture: moderngl.Texture) -> moderngl.Framebuffer:
        """A framebuffer of this target's color and depth-stencil with ``texture`` (same size)
        as a second color attachment, for a pass with two outputs; single-sampled targets
        only. The caller releases it after binding another framebuffer."""
        if self.sampling.samples:
            raise ValueError("a multisampled target takes no single-sampled attachment")
        fbo = self.ctx.framebuffer(color_attachments=[self._color, texture])
        raw.attach_depth_stencil(fbo.glo, self.depth_texture)
        return fbo

    def use(self) -> None:
        self.fbo.use()
        self.ctx.viewport = (0, 0, *self.size)

    def clear(self, rgba: tuple[float, float, float, float]) -> None:
        self.fbo.depth_mask = True
        self.fbo.clear(*rgba, depth=1.0)
        raw.clear_stencil(0)

    def read(self) -> Image:
        """(h, w, 4) uint8 RGBA of the output size, row 0 at the top (resolved, downsampled)."""
        source = self.fbo
        if self._resolve is not None:
            self.ctx.copy_framebuffer(self._resolve, self.fbo)
            source = self._resolve
        raw = source.read(components=4, alignment=1)
        w, h = self.size
        image = np.frombuffer(raw, dtype=np.uint8).reshape(h, w, 4)[::-1]
        s = self.sampling.scale
        if s > 1:
            # Box filter s×s blocks: the mean of each block's samples.
            blocks = image.reshape(h // s, s, w // s, s, 4).astype(np.uint16)
            image = ((blocks.sum(axis=(1, 3)) + (s * s) // 2) // (s * s)).astype(np.uint8)
        return np.ascontiguousarray(image)

    def release(self) -> None:
        self.fbo.release()
        self._color.release()
        raw.delete_texture(self.depth_texture)  # the external texture does not own it
        if self._resolve is not None:
            self._resolve.release()
            self._resolved_color.release()


class Releasable(Protocol):
    def release(self) -> None: ...


T = TypeVar("T", bound=Releasable)


class FramebufferPool(Generic[T]):
    """Keeps the framebuffers of recent keys (sizes): allocating one per frame costs time.

    moderngl rebinds the previously bound framebuffer after making a new one, so a pooled
    one is never released while bound: the pool binds its own 1×1 framebuffer first.
    """

    def __init__(self, ctx: moderngl.Context, capacity: int = 4) -> None:
        self.ctx = ctx
        self._idle_color = ctx.renderbuffer((1, 1), 4)
        self._idle = ctx.framebuffer(color_attachments=[self._idle_color])
        self._items: LRU[Hashable, T] = LRU(capacity, on_evict=self._release)

    def get(self, key: Hashable, make: Callable[[], T]) -> T:
        return self._items.get_or_make(key, make)

    def _release(self, item: T) -> None:
        self._idle.use()
        item.release()

    def release(self) -> None:
        self._items.clear()
        self._idle.release()
        self._idle_color.release()

"""The Renderer: one GL context, its compiled programs and its mesh caches."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

import numpy as np

from api_schemas.request import RenderRequest
from renderer.camera import View, make_view, screen_box
from renderer.vector.drawing import Fill, build_drawing, visibility_scale
from renderer.raster.frame import FrameInputs, draw_frame
from renderer.gl.buffers import GpuMesh
from renderer.gl.item_buffer import ItemTarget
from renderer.gl.context import CurrentContext, GLInfo, context_info, in_context, release_context
from renderer.gl.shaders import ProgramRegistry
from renderer.errors import LimitExceeded, RenderError
from renderer.gl.pass_cache import PassCache
from renderer.gl.targets import FramebufferPool, RenderTarget, Sampling
from renderer.mesh import Mesh, content_hash, detect_format, load_mesh
from renderer.raster.png import encode_png
from renderer.lru import LRU
from renderer.prepared import PreparedMesh
from renderer.provenance import provenance
from renderer.vector.svg import Drawing, write_svg
from renderer.vector.fill import fill_request, palette, piecewise_constant, tone_index, tone_regions
from renderer.types import Image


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

    def encode(self, *, level: int = 1) -> tuple[bytes, str]:
        """The bytes the request's ``output.format`` asks for, and their media type."""
        if self.provenance["request"]["output"]["format"] == "svg":
            return self.svg(), "image/svg+xml"
        return self.png(level=level), "image/png"


def provenance_json(p: dict[str, Any]) -> str:
    return json.dumps(p, sort_keys=True, separators=(",", ":"))


class _Cached:
    """A prepared mesh and, once drawn, its buffers in the renderer's context."""

    def __init__(self, prepared: PreparedMesh) -> None:
        self.prepared = prepared
        self.gpu: GpuMesh | None = None

    def release(self) -> None:
        if self.gpu is not None:
            self.gpu.release()
            self.gpu = None


class Renderer:
    """Owns one EGL context; not thread-safe (one per process or worker).

    Every public method makes that context current for its duration and restores the
    caller's afterwards, so several Renderers (one per GPU) and an application's own GL
    contexts can live in one thread. Prepared meshes are kept in one LRU keyed by
    :func:`renderer.mesh.content_hash` (the service's mesh id); evicting one frees its GPU
    buffers.
    """

    def __init__(self, *, cache_size: int = 16, device_index: int | None = None,
                 max_faces: int = 2_000_000, max_bytes: int = 200 * 2**20,
                 stencil_max_faces: int = 50_000) -> None:
        self.current = CurrentContext.create(device_index=device_index)
        self.ctx = self.current.ctx
        with self.current:
            self.info: GLInfo = context_info(self.ctx)
            self.programs = ProgramRegistry(self.ctx)
            self.targets: FramebufferPool[RenderTarget] = FramebufferPool(self.ctx, capacity=4)
            self.items: FramebufferPool[ItemTarget] = FramebufferPool(self.ctx, capacity=2)
        self.max_faces = max_faces
        self.max_bytes = max_bytes
        self.stencil_max_faces = stencil_max_faces
        self.meshes: LRU[str, _Cached] = LRU(cache_size, on_evict=self._release_cached)
        self.pass_cache = PassCache()

    @in_context
    def load(self, data: bytes, filename_or_format: str) -> PreparedMesh:
        """Parse and prepare ``data``; the same bytes again come from the cache."""
        key = content_hash(data, detect_format(filename_or_format))
        entry = self.meshes.get_or_make(key, lambda: _Cached(PreparedMesh.build(
            load_mesh(data, filename_or_format, max_faces=self.max_faces, max_bytes=self.max_bytes))))
        return entry.prepared

    def prepare(self, mesh: Mesh) -> PreparedMesh:
        """``mesh`` with its features, from the cache when its content hash is there."""
        return self.meshes.get_or_make(mesh.content_hash, lambda: _Cached(PreparedMesh.build(mesh))).prepared

    def cached(self, key: str) -> PreparedMesh | None:
        """The prepared mesh of content hash ``key`` if the cache holds it (now most recent)."""
        entry = self.meshes.get(key)
        return None if entry is None else entry.prepared

    def forget(self, key: str) -> None:
        """Drop the mesh of content hash ``key`` from the cache, freeing its GPU buffers."""
        self.meshes.pop(key)

    def held(self) -> tuple[str, ...]:
        """Content hashes of the cached meshes, least recently used first."""
        return tuple(self.meshes.keys())

    def _gpu(self, prepared: PreparedMesh) -> GpuMesh:
        entry = self.meshes.get_or_make(prepared.mesh.content_hash, lambda: _Cached(prepared))
        if entry.gpu is None:
            mesh = entry.prepared.mesh
            entry.gpu = GpuMesh(self.ctx, mesh.vertices, mesh.faces, entry.prepared.features.corner_normals)
        return entry.gpu

    def _release_cached(self, entry: _Cached) -> None:
        with self.current:
            entry.release()

    @in_context
    def render(self, prepared: PreparedMesh, request: RenderRequest) -> RenderResult:
        self._check_limits(prepared, request)
        out = request.output
        view = make_view(request.camera, prepared.center, prepared.radius, out.width, out.height)
        if out.format == "svg":
            return self._render_svg(prepared, request, view)
        return RenderResult(self.current, self._raster(prepared, request, view),
                            provenance(request, view, self.info))

    def _raster(self, prepared: PreparedMesh, request: RenderRequest, view: View) -> Image:
        out = request.output
        sampling = Sampling.choose(out.antialias, self.info.max_samples)
        target = self.targets.get((out.width, out.height, sampling),
                                  lambda: RenderTarget(self.ctx, out.width, out.height, sampling))
        draw_frame(FrameInputs(self.ctx, self.programs, prepared, self._gpu(prepared), request, view,
                               self.pass_cache), target)
        image = target.read()
        if out.background == "transparent":
            image = unpremultiply(image)
        return image

    def _render_svg(self, prepared: PreparedMesh, request: RenderRequest, view: View) -> RenderResult:
        """Item buffer -> visible runs -> layers; the fill pass for ``svg_fill``."""
        out = request.output
        prov = provenance(request, view, self.info)
        items = None
        scale = visibility_scale(out.width, out.height)
        if request.lines.hidden.mode != "show":
            size = (out.width * scale, out.height * scale)
            target = self.items.get(size, lambda: ItemTarget(self.ctx, *size))
            box = screen_box(view, prepared.mesh.bounds, size, margin=2)
            items = target.draw(self.programs["item"], self._gpu(prepared), view.mvp, box)
        drawing = build_drawing(prepared, request, view, items, scale, provenance_json(prov),
                                self._svg_fill(prepared, request))
        png_request = request.model_copy(update={"output": out.model_copy(update={"format": "png"})})
        return RenderResult(self.current, lambda: self._raster(prepared, png_request, view), prov, drawing)

    def _svg_fill(self, prepared: PreparedMesh, request: RenderRequest) -> Fill:
        mode = request.output.svg_fill
        fill_only = fill_request(request, vector=mode == "vector") if mode != "none" else None
        if fill_only is None:
            return Fill()
        o = fill_only.output
        view = make_view(fill_only.camera, prepared.center, prepared.radius, o.width, o.height)
        image = self._raster(prepared, fill_only, view)
        if mode == "raster":
            return Fill(raster=encode_png(image))
        colors = palette(piecewise_constant(request.fill))  # type: ignore[arg-type]
        scale = o.width // request.output.width
        return Fill(vector=tone_regions(tone_index(image, colors), colors, scale))

    def _check_limits(self, prepared: PreparedMesh, request: RenderRequest) -> None:
        wire = request.lines.wireframe
        faces = len(prepared.mesh.faces)
        raster = request.output.format == "png" or request.output.svg_fill != "none"
        if raster and wire.enabled and wire.method == "stencil" and faces > self.stencil_max_faces:
            raise LimitExceeded(
                f"the stencil wireframe draws one polygon at a time and is limited to "
                f"{self.stencil_max_faces:,} faces on this server; this mesh has {faces:,}. "
                "Use lines.wireframe.method 'polygon_offset' or 'texture', which draw the "
                "same lines in one pass"
            )

    def close(self) -> None:
        """Free every GL object, then the context (which no call may use afterwards)."""
        with self.current:
            self.meshes.clear()
            self.pass_cache.release()
            self.targets.release()
            self.items.release()
            self.programs.release()
        release_context(self.ctx)


def unpremultiply(image: Image) -> Image:
    """RGB / alpha where 0 < alpha < 255 (blending over a transparent clear premultiplies)."""
    alpha = image[..., 3:4].astype(np.float32)
    rgb = image[..., :3].astype(np.float32)
    safe = np.where(alpha > 0, alpha, 1.0)
    out = np.where(alpha > 0, np.clip(rgb * 255.0 / safe + 0.5, 0, 255), 0)
    return np.concatenate([out.astype(np.uint8), image[..., 3:4]], axis=-1)

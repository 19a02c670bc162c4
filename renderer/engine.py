"""The Renderer: one GL context, its compiled programs and its mesh caches."""

from __future__ import annotations

from dataclasses import replace
from functools import partial

import numpy as np

from api_schemas.fill import HatchFill, NoFill
from api_schemas.request import RenderRequest
from renderer.camera import View, make_view, screen_box, sphere_ahead
from renderer.errors import LimitExceeded, RenderError
from renderer.gl import raw
from renderer.gl.buffers import GpuMesh
from renderer.gl.context import CurrentContext, GLInfo, context_info, in_context, release_context
from renderer.gl.item_buffer import BackFaces, ItemTarget
from renderer.gl.pass_cache import PassCache
from renderer.gl.peel import DepthPeel
from renderer.gl.shaders import ProgramRegistry
from renderer.gl.targets import FramebufferPool, RenderTarget, Sampling
from renderer.lru import LRU
from renderer.mesh import Mesh, content_hash, detect_format, load_mesh
from renderer.plan import FramePlan, HatchPlan, asset_colors, page_plan, plan_fill_layer, plan_frame
from renderer.prepared import PreparedMesh
from renderer.provenance import provenance, provenance_json
from renderer.raster.frame import draw_frame
from renderer.raster.passes.occlusion import OcclusionTiles
from renderer.raster.passes.strokes import draw_strokes
from renderer.raster.png import encode_png
from renderer.raster.target import PassTarget
from renderer.result import RenderResult, unpremultiply
from renderer.style import RGBA
from renderer.types import Image
from renderer.vector import threads
from renderer.vector.drawing import (
    Ahead,
    Fill,
    build_drawing,
    only_styled,
    styled_triangles,
    visibility_scale,
    work_ahead,
)
from renderer.vector.fill import (
    VECTOR_SCALE,
    material_color_index,
    palette,
    piecewise_constant,
    tone_index,
    tone_regions,
)
from renderer.vector.hatch import (
    HATCH_SCALE,
    OFF_SURFACE,
    band_boundaries,
    band_fill,
    band_index,
    contour_segments,
    cut_along,
    hatch_lines,
)
from renderer.vector.page import on_page
from renderer.vector.polylines import Polylines
from renderer.vector.svg import Drawing, LineLayer, Stroke
from renderer.views import Progress, ViewsResult, view_request, view_specs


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
    def load(self, data: bytes, filename_or_format: str, *, model: str | None = None) -> PreparedMesh:
        """Parse and prepare ``data``; the same bytes again come from the cache. ``model``:
        which model file of a ``.zip`` upload holding several."""
        key = content_hash(data, detect_format(filename_or_format), model=model)
        entry = self.meshes.get_or_make(key, lambda: _Cached(PreparedMesh.build(load_mesh(
            data, filename_or_format, max_faces=self.max_faces, max_bytes=self.max_bytes, model=model, digest=key))))
        return entry.prepared

    def prepare(self, mesh: Mesh) -> PreparedMesh:
        """``mesh`` with its features, from the cache when its content hash is there."""
        return self.meshes.get_or_make(mesh.content_hash, lambda: _Cached(PreparedMesh.build(mesh))).prepared

    def adopt(self, prepared: PreparedMesh) -> PreparedMesh:
        """Keep ``prepared`` (built elsewhere: read back by :mod:`renderer.prepared_io`) in
        the cache under its content hash; the cached one if that hash is there already."""
        return self.meshes.get_or_make(prepared.mesh.content_hash, lambda: _Cached(prepared)).prepared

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
            entry.gpu = GpuMesh(self.ctx, mesh.vertices, mesh.faces, entry.prepared.features.corner_normals,
                                look=mesh)
        return entry.gpu

    def _release_cached(self, entry: _Cached) -> None:
        with self.current:
            entry.release()

    @in_context
    def render(self, prepared: PreparedMesh, request: RenderRequest) -> RenderResult:
        """Render ``request``: the raster image, or for ``output.format = svg`` the vector
        drawing (its raster image made only when asked for). One camera: a multi-view
        request goes to :meth:`render_views`."""
        if request.multi_view:
            raise RenderError(f"this request has output.layout {request.layout!r}, several "
                              "views: render it with render_views (or run)")
        return self._render(prepared, request)

    @in_context
    def render_views(self, prepared: PreparedMesh, request: RenderRequest, *,
                     progress: Progress | None = None) -> ViewsResult:
        """Render every view of a multi-view request in this context, the mesh prepared
        once; ``progress(done, total)`` after each view (it may raise to stop the work)."""
        specs = view_specs(request)
        renders = []
        for spec in specs:
            renders.append(self._render(prepared, view_request(request, spec.camera)))
            if progress is not None:
                progress(len(renders), len(specs))
        return ViewsResult(request, specs, renders, {"renderer": self.info.renderer, "gl_version": self.info.version})

    def run(self, prepared: PreparedMesh, request: RenderRequest, *,
            progress: Progress | None = None) -> RenderResult | ViewsResult:
        """:meth:`render` or :meth:`render_views`, as the request has one view or several."""
        if request.multi_view:
            return self.render_views(prepared, request, progress=progress)
        return self.render(prepared, request)

    def _render(self, prepared: PreparedMesh, request: RenderRequest) -> RenderResult:
        self._check_limits(prepared, request)
        out = request.output
        view = make_view(request.camera, prepared.center, prepared.radius, out.width, out.height)
        prov = provenance(request, view, self.info)
        if out.format == "svg":
            drawing = self._drawing(prepared, request, view, provenance_json(prov))
            return RenderResult(self.current, lambda: self._raster_request(prepared, request, view), prov, drawing)
        return RenderResult(self.current, self._raster_request(prepared, request, view), prov)

    def _raster_request(self, prepared: PreparedMesh, request: RenderRequest, view: View) -> Image:
        out = request.output
        sampling = Sampling.choose(out.antialias, self.info.max_samples)
        plan = plan_frame(prepared, request, view, scale=sampling.scale)
        if all(line.stroke is None for line in plan.lines):
            return self._raster(prepared, plan, (out.width, out.height), sampling)
        # Styled strokes come from the vector drawing, so PNG and SVG agree. Its item pass is
        # read first; then the strokes are traced and made triangles on a thread of their
        # own while this one submits the frame (its big draws let go of the GIL) and
        # llvmpipe's threads rasterise it, and the strokes are drawn over it last.
        vector = only_styled(plan_frame(prepared, request, view, vector=True))
        items, scale, layers, ahead = self._items(prepared, vector, view, out.width, out.height)

        def strokes() -> list[tuple[np.ndarray, RGBA]]:
            drawing = build_drawing(prepared, vector, items, scale, (out.width, out.height), "", Fill(), layers,
                                    ahead=ahead)
            return styled_triangles(drawing, vector)

        tracing = threads.beside(strokes)
        try:
            target = self._submit(prepared, plan, (out.width, out.height), sampling)
        finally:
            traced = tracing.result()
        target.use()
        draw_strokes(self._pass_target(target, prepared, plan, sampling), traced)
        return self._read(target, plan)

    def _raster(self, prepared: PreparedMesh, plan: FramePlan, size: tuple[int, int], sampling: Sampling) -> Image:
        """Draw ``plan`` into a pooled target of ``size`` output pixels; read it back."""
        return self._read(self._submit(prepared, plan, size, sampling), plan)

    @staticmethod
    def _read(target: RenderTarget, plan: FramePlan) -> Image:
        """The pixels of ``target`` (waiting for it), straight alpha on a transparent plan."""
        image = target.read()
        if plan.background == "transparent":
            image = unpremultiply(image)
        return image

    def _submit(self, prepared: PreparedMesh, plan: FramePlan, size: tuple[int, int], sampling: Sampling) -> RenderTarget:
        """Draw ``plan`` into a pooled target of ``size`` output pixels and flush: it
        rasterises (llvmpipe's threads, or the GPU) while the caller goes on; its
        ``read()`` waits for it. Only the caller may draw into that target before the read."""
        target = self.targets.get((*size, sampling), lambda: RenderTarget(self.ctx, *size, sampling))
        target.use()
        target.clear(plan.clear)
        draw_frame(self._pass_target(target, prepared, plan, sampling), prepared, plan)
        raw.flush()
        return target

    def _pass_target(self, target: RenderTarget, prepared: PreparedMesh, plan: FramePlan,
                     sampling: Sampling) -> PassTarget:
        with_color = None if sampling.samples else target.with_color
        occlusion = None  # the line passes' tiles, made on first use (after the surface)
        if plan.surface.writes_depth and plan.surface.method != "none":
            occlusion = OcclusionTiles(self.ctx, self.programs, self.pass_cache, target.depth_texture, target.size,
                                       sampling.samples)
        return PassTarget(self.ctx, self.programs, self.pass_cache, target.fbo, target.size, sampling.scale,
                          self._gpu(prepared), plan.view, sampling.samples, with_color,
                          depth=target.depth, occlusion=occlusion)

    def _drawing(self, prepared: PreparedMesh, request: RenderRequest, view: View, metadata: str) -> Drawing:
        """Item buffer -> visible runs -> layers; the fill layer for ``svg_fill`` (a vector
        hatch: its lines, the bottom pen); on the page of ``output.page``."""
        out = request.output
        plan = plan_frame(prepared, request, view, vector=True)
        fill, hatch = request.fill, plan.surface.hatch
        if not (isinstance(fill, HatchFill) and out.svg_fill == "vector" and hatch is not None):
            drawing, _, _ = self._trace(prepared, plan, view, out.width, out.height, metadata,
                                        self._svg_fill(prepared, request))
            return on_page(drawing, page_plan(out))
        items, scale, layers, ahead = self._items(prepared, plan, view, out.width, out.height)
        # the band image rasterises while the lines are traced (CPU): it is read after them
        bands = self._band_image(prepared, request, fill)
        drawing = build_drawing(prepared, plan, items, scale, (out.width, out.height), metadata, Fill(), layers,
                                ahead=ahead)
        drawn = {layer.name: layer.lines for layer in drawing.layers}
        layer = self._svg_hatch(prepared, request, fill, hatch, band_index(bands.read()), items, scale, drawn)
        return on_page(replace(drawing, layers=[layer, *drawing.layers]), page_plan(out))  # hatch: the bottom pen

    def _trace(self, prepared: PreparedMesh, plan: FramePlan, view: View, width: int, height: int,
               metadata: str, fill: Fill) -> tuple[Drawing, np.ndarray | None, int]:
        """The drawing of the vector ``plan`` at ``width`` × ``height`` output pixels, the item
        buffer it was traced against (None: nothing hidden) and that buffer's scale."""
        items, scale, layers, ahead = self._items(prepared, plan, view, width, height)
        drawing = build_drawing(prepared, plan, items, scale, (width, height), metadata, fill, layers, ahead=ahead)
        return drawing, items, scale

    def _items(self, prepared: PreparedMesh, plan: FramePlan, view: View, width: int,
               height: int) -> tuple[np.ndarray | None, int, list[np.ndarray] | None, Ahead | None]:
        """The item buffer the vector ``plan`` is traced against, its scale, the peeled layers
        of the occlusion levels, and the drawing's work that needs no buffer (:func:`work_ahead`,
        on another core while the driver draws it); None for what is not made."""
        items = None
        layers = None
        scale = visibility_scale(width, height)
        ahead = None
        if plan.hidden.removed:
            size = (width * scale, height * scale)
            target = self.items.get(size, lambda: ItemTarget(self.ctx, *size))
            box = screen_box(view, prepared.bounds, size, margin=2)
            working = threads.start(partial(work_ahead, prepared, plan, (size[1], size[0]), scale))
            backs = BackFaces(self.programs, self.pass_cache, view,
                              hidden=prepared.closed_outward and sphere_ahead(view, prepared.center, prepared.radius))
            items = target.draw(self.programs["item"], self._gpu(prepared), view.mvp, box, backs=backs)
            ahead = working.result()
            if plan.hidden.drawn and plan.hidden.levels:
                peel = self.pass_cache.lru("depth_peel", 2, lambda p: p.release()).get_or_make(
                    size, lambda: DepthPeel(self.ctx, *size))
                peel.peel(self.programs["peel"], self._gpu(prepared), view.mvp)
                layers = peel.items()
        return items, scale, layers, ahead

    def _band_image(self, prepared: PreparedMesh, request: RenderRequest, fill: HatchFill) -> RenderTarget:
        """The hatch's bands drawn at ``HATCH_SCALE`` × the size as exact tones
        (:func:`band_fill`), submitted (:meth:`_submit`): read it for :func:`band_index`."""
        out = request.output
        size = (out.width * HATCH_SCALE, out.height * HATCH_SCALE)
        view = make_view(request.camera, prepared.center, prepared.radius, *size)
        plan = plan_fill_layer(prepared, request, band_fill(fill), view, scale=1, background=OFF_SURFACE)
        return self._submit(prepared, plan, size, Sampling.choose(1, self.info.max_samples))

    def _svg_hatch(self, prepared: PreparedMesh, request: RenderRequest, fill: HatchFill, hatch: HatchPlan,
                   index: np.ndarray, items: np.ndarray | None, scale: int, drawn: dict[str, Polylines]) -> LineLayer:
        """The hatch layer: the band ``index`` (:meth:`_band_image`) cut along the visible
        contours (``drawn``: the drawing's own silhouettes and boundaries, where it has
        them), traced, and filled with clipped parallel lines."""
        out = request.output
        full = make_view(request.camera, prepared.center, prepared.radius, out.width, out.height)
        index = cut_along(index, contour_segments(prepared, full, items, scale, drawn), HATCH_SCALE)
        blank = frozenset(k for k, s in enumerate(hatch.spacing) if s <= 0)  # nothing to clip: not traced
        lines, _ = hatch_lines(band_boundaries(index, fill.bands, HATCH_SCALE, blank), hatch, out.height)
        return LineLayer("hatch", Stroke(hatch.ink.color, hatch.ink.width), lines)

    def _svg_fill(self, prepared: PreparedMesh, request: RenderRequest) -> Fill:
        """The fill layer under the lines: an embedded PNG (``raster``) or its tone regions
        traced (``vector``, from a piecewise-constant fill at ``VECTOR_SCALE`` × the size)."""
        mode, fill, out = request.output.svg_fill, request.fill, request.output
        if mode == "none" or isinstance(fill, NoFill):
            return Fill()
        if mode == "raster":
            sampling = Sampling.choose(out.antialias, self.info.max_samples)
            view = make_view(request.camera, prepared.center, prepared.radius, out.width, out.height)
            plan = plan_fill_layer(prepared, request, fill, view, scale=sampling.scale,
                                   asset=asset_colors(prepared, fill))
            return Fill(raster=encode_png(self._raster(prepared, plan, (out.width, out.height), sampling)))
        if isinstance(fill, HatchFill):
            raise RenderError("a hatch fill's vector layer is its lines (Renderer._svg_hatch)")
        # The traced (vector) layer: a piecewise-constant fill rendered at VECTOR_SCALE x the
        # size without antialiasing, its tones (or the asset's colors per material) traced.
        size = (out.width * VECTOR_SCALE, out.height * VECTOR_SCALE)
        shading = piecewise_constant(fill)
        sampling = Sampling.choose(1, self.info.max_samples)
        view = make_view(request.camera, prepared.center, prepared.radius, *size)
        asset = asset_colors(prepared, fill)
        plan = plan_fill_layer(prepared, request, shading, view, scale=sampling.scale, asset=asset)
        image = self._raster(prepared, plan, size, sampling)
        if asset:
            # one region per (material, color) present: the face under each pixel says which
            # material it is (item buffer at the fill's size, same rasterization)
            target = self.items.get(size, lambda: ItemTarget(self.ctx, *size))
            items = target.draw(self.programs["item"], self._gpu(prepared), view.mvp)
            index, colors = material_color_index(image, items, prepared.mesh.face_material)
        else:
            colors = palette(shading)
            index = tone_index(image, colors)
        return Fill(vector=tone_regions(index, colors, VECTOR_SCALE))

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

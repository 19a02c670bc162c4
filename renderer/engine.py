"""The Renderer: one GL context, its compiled programs and its mesh caches."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Any

import numpy as np

from api_schemas.request import RenderRequest
from renderer.camera import make_view
from renderer.frame import FrameInputs, draw_frame
from renderer.gl.buffers import GpuMesh
from renderer.gl.context import GLInfo, context_info, create_context, release_context
from renderer.gl.shaders import ProgramRegistry
from renderer.errors import LimitExceeded, RenderError
from renderer.gl.targets import Sampling, TargetPool
from renderer.mesh import Mesh, load_mesh
from renderer.png import encode_png
from renderer.prepared import LRU, PreparedMesh
from renderer.provenance import provenance
from renderer.types import Image


@dataclass(frozen=True, eq=False)
class RenderResult:
    image: Image  # (h, w, 4) uint8 RGBA, row 0 the top, straight (not premultiplied) alpha
    provenance: dict[str, Any]

    def png(self, *, level: int = 1) -> bytes:
        return encode_png(self.image, text={"inkmesh": provenance_json(self.provenance)}, level=level)

    def svg(self) -> bytes:
        raise RenderError("SVG output is not implemented yet; request output.format 'png'")

    def encode(self, *, level: int = 1) -> tuple[bytes, str]:
        """The bytes the request's ``output.format`` asks for, and their media type."""
        if self.provenance["request"]["output"]["format"] == "svg":
            return self.svg(), "image/svg+xml"
        return self.png(level=level), "image/png"


def provenance_json(p: dict[str, Any]) -> str:
    import json

    return json.dumps(p, sort_keys=True, separators=(",", ":"))


class Renderer:
    """Owns one EGL context; not thread-safe (one per process or worker)."""

    def __init__(self, *, cache_size: int = 16, device_index: int | None = None,
                 max_faces: int = 2_000_000, stencil_max_faces: int = 50_000) -> None:
        self.ctx = create_context(device_index=device_index)
        self.info: GLInfo = context_info(self.ctx)
        self.programs = ProgramRegistry(self.ctx)
        self.max_faces = max_faces
        self.stencil_max_faces = stencil_max_faces
        self.meshes: LRU[str, PreparedMesh] = LRU(cache_size)
        self.gpu: LRU[str, GpuMesh] = LRU(cache_size, on_evict=GpuMesh.release)
        self.targets = TargetPool(self.ctx)

    def load(self, data: bytes, filename_or_format: str) -> PreparedMesh:
        """Parse and prepare ``data``; the same bytes again come from the cache."""
        key = hashlib.sha256(data).hexdigest() + ":" + filename_or_format.rsplit(".", 1)[-1].lower()
        return self.meshes.get_or_make(
            key, lambda: PreparedMesh.build(load_mesh(data, filename_or_format, max_faces=self.max_faces))
        )

    def prepare(self, mesh: Mesh) -> PreparedMesh:
        return self.meshes.get_or_make(mesh.content_hash, lambda: PreparedMesh.build(mesh))

    def _gpu(self, prepared: PreparedMesh) -> GpuMesh:
        mesh = prepared.mesh
        return self.gpu.get_or_make(
            mesh.content_hash,
            lambda: GpuMesh(self.ctx, mesh.vertices, mesh.faces, prepared.features.corner_normals),
        )

    def render(self, prepared: PreparedMesh, request: RenderRequest) -> RenderResult:
        self._check_limits(prepared, request)
        out = request.output
        view = make_view(request.camera, prepared.center, prepared.radius, out.width, out.height)
        sampling = Sampling.choose(out.antialias, self.info.max_samples)
        target = self.targets.get(out.width, out.height, sampling)
        draw_frame(FrameInputs(self.ctx, self.programs, prepared, self._gpu(prepared), request, view), target)
        image = target.read()
        if out.background == "transparent":
            image = unpremultiply(image)
        return RenderResult(image, provenance(request, view, self.info))

    def _check_limits(self, prepared: PreparedMesh, request: RenderRequest) -> None:
        wire = request.lines.wireframe
        faces = len(prepared.mesh.faces)
        if wire.enabled and wire.method == "stencil" and faces > self.stencil_max_faces:
            raise LimitExceeded(
                f"the stencil wireframe draws one polygon at a time and is limited to "
                f"{self.stencil_max_faces:,} faces on this server; this mesh has {faces:,}. "
                "Use lines.wireframe.method 'polygon_offset' or 'texture', which draw the "
                "same lines in one pass"
            )

    def close(self) -> None:
        self.gpu.clear()
        self.targets.release()
        self.programs.release()
        release_context(self.ctx)


def unpremultiply(image: Image) -> Image:
    """RGB / alpha where 0 < alpha < 255 (blending over a transparent clear premultiplies)."""
    alpha = image[..., 3:4].astype(np.float32)
    rgb = image[..., :3].astype(np.float32)
    safe = np.where(alpha > 0, alpha, 1.0)
    out = np.where(alpha > 0, np.clip(rgb * 255.0 / safe + 0.5, 0, 255), 0)
    return np.concatenate([out.astype(np.uint8), image[..., 3:4]], axis=-1)

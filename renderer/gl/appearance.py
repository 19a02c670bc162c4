"""An asset's look on the GPU: a soup of the corners sorted by material, with per-corner color
and UV, and each material's texture.

A fill with asset colors draws one range of its soup per material (its base color, texture,
alpha cutoff and unlit flag as uniforms): a draw per material, not per face group. The
surface soup of :class:`GpuMesh` keeps the face order, so face ids (the item buffer) are
unchanged.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import moderngl
import numpy as np

from renderer.assets.materials import AlphaMode, Material
from renderer.assets.textures import Filter, Texture
from renderer.gl import raw
from renderer.gl.shaders import uniform, write_matrix
from renderer.lru import LRU
from renderer.mesh import Mesh

WHITE = Material(name="default")  # faces without a material: base color white, untextured
_TEXTURE_UNIT = 3  # units 0..2 are the toon ramps and the wire ramp


@dataclass(frozen=True)
class MaterialRange:
    material: Material
    first: int  # first corner in the index buffer
    count: int  # corners


def _gl_texture(ctx: moderngl.Context, texture: Texture) -> moderngl.Texture:
    """RGBA8 as stored (sRGB values, no decoding), row 0 = t 0 = glTF's v 0 (the top), mipmapped."""
    pixels = np.ascontiguousarray(texture.pixels, dtype=np.uint8)
    h, w = pixels.shape[:2]
    gl = ctx.texture((w, h), 4, pixels.tobytes())
    sampler = texture.sampler
    mipmapped = sampler.min_filter >= Filter.NEAREST_MIPMAP_NEAREST
    if mipmapped:
        gl.build_mipmaps()
    gl.filter = (int(sampler.min_filter), int(sampler.mag_filter))
    # moderngl says repeat or clamp only: the glTF enums are GL's own, set as they are
    raw.texture_wrap(gl.glo, int(sampler.wrap_s), int(sampler.wrap_t))
    return gl


class GpuAppearance:
    """The look of one mesh in one context (made on the first asset-colored fill).

    One non-indexed soup per shading-normal level, its corners sorted by material and
    interleaved (position, normal, RGBA8 color, UV: 36 bytes a corner): each material is one
    contiguous range, drawn with ``glDrawArrays`` (an index buffer over the soup cost 20 %
    of the frame on llvmpipe).
    """

    def __init__(self, ctx: moderngl.Context, mesh: Mesh) -> None:
        self.ctx = ctx
        self.mesh = mesh
        f = len(mesh.faces)
        self.order = np.argsort(mesh.face_material, kind="stable")  # faces, by material
        self.vertex_colors = mesh.corner_color is not None  # else every corner is white
        color = mesh.corner_color if mesh.corner_color is not None else np.ones((f, 3, 4), np.float32)
        uv = mesh.corner_uv if mesh.corner_uv is not None else np.zeros((f, 3, 2), np.float32)
        self._color = np.round(np.clip(color[self.order], 0, 1) * 255).astype(np.uint8).reshape(-1, 4)
        self._uv = uv[self.order].reshape(-1, 2).astype(np.float32)
        ids, starts, counts = np.unique(mesh.face_material[self.order], return_index=True, return_counts=True)
        self.ranges = [MaterialRange(mesh.materials[i] if i >= 0 else WHITE, 3 * int(s), 3 * int(c))
                       for i, s, c in zip(ids.tolist(), starts.tolist(), counts.tolist(), strict=True)]
        self._textures: dict[int, moderngl.Texture] = {}
        self._soups: LRU[int, tuple[moderngl.Buffer, dict[int, moderngl.VertexArray]]] = LRU(2, on_evict=_release_soup)
        self.nbytes = 0

    def _soup(self, level: int, corner_normals: Callable[[], np.ndarray]) -> tuple[moderngl.Buffer, dict[int, moderngl.VertexArray]]:
        def make() -> tuple[moderngl.Buffer, dict[int, moderngl.VertexArray]]:
            corners = self.mesh.vertices[self.mesh.faces[self.order]].reshape(-1, 3)
            normals = corner_normals()[self.order].reshape(-1, 3)
            record = np.dtype([("p", "<f4", 3), ("n", "<f4", 3), ("c", "u1", 4), ("uv", "<f4", 2)])
            soup = np.empty(len(corners), dtype=record)
            soup["p"], soup["n"], soup["c"], soup["uv"] = corners, normals, self._color, self._uv
            buffer = self.ctx.buffer(soup.tobytes())
            self.nbytes += buffer.size
            return buffer, {}

        return self._soups.get_or_make(level, make)

    def vao(self, program: moderngl.Program, level: int, corner_normals: Callable[[], np.ndarray]) -> moderngl.VertexArray:
        """The soup of shading-normal ``level`` (``corner_normals()``: its (f, 3, 3) normals)
        bound to ``program``; corner ``3k..3k+2`` is face ``order[k]``."""
        buffer, vaos = self._soup(level, corner_normals)
        vao = vaos.get(program.glo)
        if vao is None:
            # attributes a program does not read (flat has no normals, a mesh without vertex
            # colors is drawn without them) are skipped over
            fields = (("in_position", "3f", "12x"), ("in_normal", "3f", "12x"), ("in_color", "4f1", "4x"),
                      ("in_uv", "2f", "8x"))
            layout = " ".join(kind if name in program else skip for name, kind, skip in fields)
            names = [name for name, _, _ in fields if name in program]
            vao = vaos[program.glo] = self.ctx.vertex_array(program, [(buffer, layout, *names)])
        return vao

    def bind(self, program: moderngl.Program, material: Material) -> None:
        """``material``'s uniforms and texture on ``program``."""
        uniform(program, "u_base_texture").value = _TEXTURE_UNIT
        uniform(program, "u_base_color").value = material.base_color
        if "u_alpha_cutoff" in program:  # the MASK program
            uniform(program, "u_alpha_cutoff").value = material.alpha_cutoff if material.alpha_mode is AlphaMode.MASK else -1.0
        if "u_unlit" in program:  # flat is unlit anyway: the compiler drops it
            uniform(program, "u_unlit").value = material.unlit
        uniform(program, "u_textured").value = material.texture is not None
        if material.texture is not None:
            self._texture(material.texture).use(location=_TEXTURE_UNIT)
            write_matrix(program, "u_uv_transform", material.texture.uv_transform)

    @property
    def masked(self) -> bool:
        """Some material has alphaMode MASK (it needs the program that discards)."""
        return any(r.material.alpha_mode is AlphaMode.MASK for r in self.ranges)

    def draw(self, program: moderngl.Program, level: int, corner_normals: Callable[[], np.ndarray], *,
             masked: moderngl.Program | None = None) -> None:
        """Every material's faces with its uniforms and texture (the caller set the rest);
        MASK materials with ``masked``, the program that discards below the cutoff."""
        for r in self.ranges:
            use = masked if masked is not None and r.material.alpha_mode is AlphaMode.MASK else program
            self.bind(use, r.material)
            self.vao(use, level, corner_normals).render(moderngl.TRIANGLES, vertices=r.count, first=r.first)

    def _texture(self, texture: Texture) -> moderngl.Texture:
        gl = self._textures.get(id(texture))
        if gl is None:
            gl = self._textures[id(texture)] = _gl_texture(self.ctx, texture)
            self.nbytes += texture.width * texture.height * 4
        return gl

    def release(self) -> None:
        self._soups.clear()
        for texture in self._textures.values():
            texture.release()


def _release_soup(soup: tuple[moderngl.Buffer, dict[int, moderngl.VertexArray]]) -> None:
    buffer, vaos = soup
    for vao in vaos.values():
        vao.release()
    buffer.release()

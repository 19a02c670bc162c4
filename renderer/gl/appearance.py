"""An asset's look on the GPU: per-corner color and UV beside the surface soup, the corners
sorted by material into one index buffer, and each material's texture.

A fill with asset colors draws one range of that index buffer per material (its base color,
texture, alpha cutoff and unlit flag as uniforms): a draw per material, not per face group.
The soup itself keeps the face order, so face ids (the item buffer) are unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from renderer.assets.materials import AlphaMode, Material
from renderer.assets.textures import Filter, Texture, Wrap
from renderer.gl.shaders import uniform, write_matrix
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
    # moderngl offers repeat or clamp; MIRRORED_REPEAT reads as REPEAT (documented).
    gl.repeat_x = sampler.wrap_s != Wrap.CLAMP_TO_EDGE
    gl.repeat_y = sampler.wrap_t != Wrap.CLAMP_TO_EDGE
    return gl


class GpuAppearance:
    """The look buffers of one mesh in one context (made on the first asset-colored fill)."""

    def __init__(self, ctx: moderngl.Context, mesh: Mesh) -> None:
        self.ctx = ctx
        f = len(mesh.faces)
        color = mesh.corner_color if mesh.corner_color is not None else np.ones((f, 3, 4), np.float32)
        uv = mesh.corner_uv if mesh.corner_uv is not None else np.zeros((f, 3, 2), np.float32)
        look = np.concatenate([color, uv], axis=2).reshape(-1, 6).astype(np.float32)
        self.look = ctx.buffer(np.ascontiguousarray(look).tobytes())
        order = np.argsort(mesh.face_material, kind="stable")
        corners = (order[:, None] * 3 + np.arange(3)[None, :]).astype(np.int32)
        self.index = ctx.buffer(np.ascontiguousarray(corners).tobytes())
        ids, starts, counts = np.unique(mesh.face_material[order], return_index=True, return_counts=True)
        self.ranges = [MaterialRange(mesh.materials[i] if i >= 0 else WHITE, 3 * int(s), 3 * int(c))
                       for i, s, c in zip(ids.tolist(), starts.tolist(), counts.tolist(), strict=True)]
        self._textures: dict[int, moderngl.Texture] = {}
        self._vaos: dict[tuple[int, int], moderngl.VertexArray] = {}
        self.nbytes = self.look.size + self.index.size

    def vao(self, program: moderngl.Program, surface: moderngl.Buffer) -> moderngl.VertexArray:
        key = (program.glo, surface.glo)
        vao = self._vaos.get(key)
        if vao is None:
            # attributes a program does not read (flat has no normals) are skipped over
            normal = "in_normal" in program
            surface_layout = ("3f 3f", "in_position", "in_normal") if normal else ("3f 12x", "in_position")
            vao = self.ctx.vertex_array(
                program, [(surface, *surface_layout), (self.look, "4f 2f", "in_color", "in_uv")],
                index_buffer=self.index, index_element_size=4)
            self._vaos[key] = vao
        return vao

    def forget_surface(self, glo: int) -> None:
        """Release the VAOs over the surface buffer ``glo`` (about to be released)."""
        for key in [k for k in self._vaos if k[1] == glo]:
            self._vaos.pop(key).release()

    def draw(self, program: moderngl.Program, surface: moderngl.Buffer) -> None:
        """Every material's faces with its uniforms and texture (the caller set the rest)."""
        vao = self.vao(program, surface)
        uniform(program, "u_base_texture").value = _TEXTURE_UNIT
        for r in self.ranges:
            m = r.material
            uniform(program, "u_base_color").value = m.base_color
            uniform(program, "u_alpha_cutoff").value = m.alpha_cutoff if m.alpha_mode is AlphaMode.MASK else -1.0
            if "u_unlit" in program:  # flat is unlit anyway: the compiler drops it
                uniform(program, "u_unlit").value = m.unlit
            uniform(program, "u_textured").value = m.texture is not None
            if m.texture is not None:
                self._texture(m.texture).use(location=_TEXTURE_UNIT)
                write_matrix(program, "u_uv_transform", m.texture.uv_transform)
            vao.render(moderngl.TRIANGLES, vertices=r.count, first=r.first)

    def _texture(self, texture: Texture) -> moderngl.Texture:
        gl = self._textures.get(id(texture))
        if gl is None:
            gl = self._textures[id(texture)] = _gl_texture(self.ctx, texture)
            self.nbytes += texture.width * texture.height * 4
        return gl

    def release(self) -> None:
        for vao in self._vaos.values():
            vao.release()
        for texture in self._textures.values():
            texture.release()
        self.look.release()
        self.index.release()

"""Silhouette by sphere-map texture (the lecture's "renderização direta com textura").

The surface is drawn again over the fill with a texture indexed by the view-space normal:
a sphere map whose rim, ``n·v → 0``, is dark. Where the sphere map is sampled matters less
than *which mip level*: every level holds a dark ring ``width`` texels wide of its own
resolution, and the hardware picks the level whose texels match the screen rate at which the
normal turns. On a sphere of screen radius ``R`` px the map coordinate moves ``1 / 2R`` per
pixel, the level of ``2R`` texels is chosen, and ``width`` texels there are ``width`` pixels:
the line width stays even across sizes and distances (the lecture's "uso de mipmapping").

The normals are the smooth, position-merged vertex normals: at an outline edge they average
the front and the back face, so ``n·v`` passes through 0 there even on hard-edged meshes.

Trade-off (the method's nature): the width is even only while the normal turns at a steady
rate across the ring. Flat regions seen edge-on (fandisk's planes) turn no normal and go
dark in a broad smear; where the normal turns faster than ``MAX_NV`` allows (ears, bumps
of a scan, the facets of a coarse mesh) the line thins and breaks and bumps get dark
flecks; the finest level (the framebuffer's size) caps how flat a region may be before its
ring widens. The ring lies on the surface, inside the outline, not across it.

Where the fill can carry it (a flat, lambert, toon or gooch fill in a uniform color that
writes depth) the ink is drawn in the fill's own pass (the ``fill_<mode>_sil`` programs,
``shaders/include/silhouette_ink.glsl``): the same interpolants, mip level and "over", so
the surface is rasterised once instead of twice; the two differ by the rounding of the
blend (the separate pass blends over the fill already stored in 8 bits), at most one level.
Asset colors, hatch fills, fill ``none`` and the x-ray (``hidden.mode = show``) keep the
separate pass.
"""

from __future__ import annotations

import moderngl
import numpy as np

from api_schemas.fill import FlatFill, GoochFill, LambertFill, ToonFill
from api_schemas.lines import TextureSilhouette
from renderer.camera import View, view_cosines
from renderer.gl.pass_cache import PassCache
from renderer.gl.shaders import uniform, write_matrix
from renderer.gl.state import GLState
from renderer.plan import PolygonOffset, SilhouettePass, SurfacePlan
from renderer.prepared import PreparedMesh
from renderer.raster.target import PassTarget
from renderer.types import Faces

# The ring never reaches beyond this n·v. Where the normal turns so fast that a ring of
# ``width`` pixels would (small bumps, noisy scans, thin parts), coarse levels keep their
# ring at this n·v and the line thins, rather than every bump going dark.
MAX_NV = 0.7
_RIM_REACH = 1.0 - float(np.sqrt(1.0 - MAX_NV**2))  # the same bound as 1 − ρ
_FACE_MARGIN = 0.1

# Units 0..3 are the toon ramps, the wire ramp and an asset's texture.
_INK_UNIT = 4
_FOLDED_FILLS = (FlatFill, LambertFill, ToonFill, GoochFill)

# Sphere maps kept per context, by (size, ring width in texels): building one costs ~20 ms.
_RING_CACHE = 4


def ring_level(size: int, width: float) -> np.ndarray:
    """(size, size) uint8 ink of one mip level: 255 within ``width`` texels of the rim.

    Texel centre ``(i + ½) / size`` is the map coordinate ``st``; ``ρ = |2 st − 1|`` is
    ``sin`` of the angle between normal and view vector, and the rim lies
    ``(1 − ρ) · size / 2`` texels away (outside the disc, ρ > 1, is all ink: bilinear
    filtering at the rim reads it). The ring is ``width`` texels, at most ``_RIM_REACH`` of
    the radius; a half-texel ramp either side antialiases it.
    """
    c = (np.arange(size, dtype=np.float32) + 0.5) / size * 2.0 - 1.0
    rho = np.sqrt(c[:, None] ** 2 + c[None, :] ** 2)
    ring = min(width, _RIM_REACH * size / 2.0)
    ink = np.clip(ring + 0.5 - (1.0 - rho) * (size / 2.0), 0.0, 1.0)
    return np.round(ink * 255.0).astype(np.uint8)


def texture_size(fbo_size: tuple[int, int]) -> int:
    """Finest level: a power of two covering the framebuffer, so a sphere filling the frame
    still samples a level as fine as its pixels."""
    return 1 << max(4, int(np.ceil(np.log2(max(fbo_size)))))


def _make_ring(ctx: moderngl.Context, size: int, width: float) -> moderngl.Texture:
    texture = ctx.texture((size, size), 1, dtype="f1")
    texture.build_mipmaps()  # allocates the chain; each level is then written with its ring
    for level in range(size.bit_length()):
        texture.write(ring_level(size >> level, width).tobytes(), level=level)
    texture.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
    texture.repeat_x = texture.repeat_y = False
    return texture


def sphere_map(ctx: moderngl.Context, cache: PassCache, size: int, width: float) -> moderngl.Texture:
    lru = cache.lru("sphere_maps", _RING_CACHE, lambda t: t.release())
    ring: moderngl.Texture = lru.get_or_make((size, round(width, 3)), lambda: _make_ring(ctx, size, width))
    return ring


def folds_into_fill(surface: SurfacePlan, sil: SilhouettePass | None) -> bool:
    """Whether the fill of ``surface`` draws the sphere-map ink of ``sil`` in its own pass."""
    return (sil is not None and isinstance(sil.style, TextureSilhouette)
            and surface.method in ("fill", "texture_wireframe") and isinstance(surface.fill, _FOLDED_FILLS)
            and not surface.asset and surface.writes_depth)


def bind_folded_ink(t: PassTarget, program: moderngl.Program, sil: SilhouettePass) -> None:
    """The ink uniforms and ring texture of ``sil`` on a ``fill_<mode>_sil`` program."""
    uniform(program, "u_sil_color").value = sil.ink.rgba
    uniform(program, "u_sil_orthographic").value = t.view.orthographic
    uniform(program, "u_sil_ring").value = _INK_UNIT
    sphere_map(t.ctx, t.cache, texture_size(t.size), sil.ink.width).use(location=_INK_UNIT)


def ring_faces(prepared: PreparedMesh, view: View) -> Faces:
    """(k, 3) int32: the faces that can show ink, those with a corner whose smooth normal is
    within ``MAX_NV`` (+ a margin for the ring's ramp and the per-fragment view vector) of
    tangent to the view. The interpolated, renormalised normal of a face is no nearer to
    tangent than its nearest corner, so the others draw nothing; faces wholly turned away
    are hidden. Near a third of the bunny's faces from the default view.
    """
    nv = view_cosines(view, prepared.features.vertex_normals, prepared.mesh.vertices)[prepared.mesh.faces]
    near = (nv.min(axis=1) < MAX_NV + _FACE_MARGIN) & (nv.max(axis=1) > -MAX_NV - _FACE_MARGIN)
    faces: Faces = prepared.mesh.faces[near]
    return faces


def draw_texture_silhouette(t: PassTarget, prepared: PreparedMesh, sil: SilhouettePass,
                            offset: PolygonOffset) -> None:
    """Blend the sphere-map ink over the filled surface.

    The faces near the outline (:func:`ring_faces`) are drawn again, depth test ``<=`` with
    the fill's polygon offset less one unit (the fill's factor is at least
    ``offset.factor``), so exactly the visible surface passes; no depth is written.
    ``sil.ink.width`` is framebuffer pixels.
    """
    faces = ring_faces(prepared, t.view)
    if len(faces) == 0:
        return
    program = t.programs["silhouette_texture"]
    write_matrix(program, "u_mvp", t.view.mvp)
    write_matrix(program, "u_view", t.view.view)
    uniform(program, "u_color").value = sil.ink.rgba
    uniform(program, "u_orthographic").value = t.view.orthographic
    uniform(program, "u_sphere").value = 0
    sphere_map(t.ctx, t.cache, texture_size(t.size), sil.ink.width).use(location=0)
    state = GLState(depth_func="<=", depth_write=False, blend=True,
                    polygon_offset=(offset.factor, offset.units - 1.0))
    vao, index = t.gpu.smooth_faces_vao(program, prepared.features.vertex_normals, faces)
    with t.state(state):
        vao.render(moderngl.TRIANGLES)
    vao.release()
    index.release()

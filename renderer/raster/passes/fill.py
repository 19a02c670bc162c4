"""Surface fill pass: none (depth only), flat, lambert, toon, gooch, hatch."""

from __future__ import annotations

from contextlib import ExitStack

import moderngl
import numpy as np

from api_schemas.fill import Fill, FlatFill, GoochFill, HatchFill, LambertFill, NoFill, ToonFill
from api_schemas.lines import ImageSpace, TextureSilhouette
from renderer.camera import View, sphere_ahead
from renderer.gl import raw
from renderer.gl.appearance import GpuAppearance
from renderer.gl.shaders import ProgramRegistry, uniform, write_matrix
from renderer.gl.state import GLState
from renderer.plan import HatchPlan, Ink, SilhouettePass, SurfacePlan
from renderer.prepared import PreparedMesh
from renderer.raster.passes.back_faces import back_state, bind_back_face_test, build_grid
from renderer.raster.passes.hatch import bind_hatch, hatch_program_name
from renderer.raster.passes.image_space import bind_gbuffer_output, gbuffer_fill_target
from renderer.raster.passes.lines_texture import bind_wire_texture
from renderer.raster.passes.silhouette import carried_by_fill
from renderer.raster.passes.silhouette_texture import bind_folded_ink
from renderer.raster.passes.toon import bind_toon
from renderer.raster.passes.wire_edges import WireSides, bind_wire_sides
from renderer.raster.target import PassTarget
from renderer.style import gooch_tints, rgba

SCENE_FACES = 1 << 14  # faces per flushed run of the fill (see draw_in_scenes)
MAX_SCENES = 8
_PROGRAM = {NoFill: "fill_depth", FlatFill: "fill_flat", LambertFill: "fill_lambert",
            ToonFill: "fill_toon", GoochFill: "fill_gooch"}


def fill_program(programs: ProgramRegistry, fill: Fill, *, wire: bool = False,
                 asset: bool = False, vertex_color: bool = False, mask: bool = False,
                 hatch: HatchPlan | None = None, carried: SilhouettePass | None = None) -> moderngl.Program:
    """The program of ``fill``; a hatch fill's comes from its plan (screen or object space).
    ``vertex_color``: the asset program that reads the mesh's vertex colors (meshes without
    them are drawn with the one that has no such varying); ``mask``: the asset program that
    discards below a MASK material's alpha cutoff;
    ``carried``: the silhouette the fill draws in its own pass (the texture method's ink, or
    the image-space method's G-buffer as a second output)."""
    if isinstance(fill, HatchFill):
        if hatch is None:
            raise ValueError("a hatch fill is drawn from its HatchPlan")
        return programs[hatch_program_name(hatch) + ("_wire" if wire else "")]
    variant = ("_asset" + ("_vc" if vertex_color else "") + ("_mask" if mask else "")) if asset else ""
    carry = "" if carried is None else "_gbuf" if isinstance(carried.style, ImageSpace) else "_sil"
    return programs[_PROGRAM[type(fill)] + variant + ("_wire" if wire else "") + carry]


def surface_buffer(t: PassTarget, prepared: PreparedMesh, surface: SurfacePlan) -> moderngl.Buffer:
    """The soup with the plan's shading normals (crease-split, or smoothed)."""
    return t.gpu.smoothed_surface(surface.smoothing, lambda: prepared.shading_normals(surface.smoothing))


def draw_fill(t: PassTarget, prepared: PreparedMesh, surface: SurfacePlan, light: np.ndarray,
              carried: SilhouettePass | None = None, sides: WireSides | None = None) -> None:
    """Fill the surface, writing depth unless ``surface.writes_depth`` is off, pushed back by
    ``surface.offset`` (glPolygonOffset). The ``texture_wireframe`` method draws its 1D-texture
    wireframe (``surface.wire``) in the same pass; ``carried``: a silhouette whose surface
    work this pass does too (:func:`renderer.raster.passes.silhouette.carried_by_fill`): the
    texture method's ink, or the image-space method's G-buffer. ``sides``: the polygon-offset
    wireframe's edges this pass inks (:mod:`renderer.raster.passes.wire_edges`)."""
    if carried is not None and not carried_by_fill(t, surface, carried):
        raise ValueError("this fill cannot carry the silhouette: draw it as its own pass")
    with ExitStack() as stack:
        if carried is not None and isinstance(carried.style, ImageSpace):
            t = stack.enter_context(gbuffer_fill_target(t, prepared, carried))
        _draw_fill(t, prepared, surface, light, carried, sides)


def _draw_fill(t: PassTarget, prepared: PreparedMesh, surface: SurfacePlan, light: np.ndarray,
               carried: SilhouettePass | None, sides: WireSides | None) -> None:
    fill = surface.fill
    wire: Ink | None = surface.wire if surface.method == "texture_wireframe" else None
    vertex_color = surface.asset and t.gpu.appearance().vertex_colors
    if sides is not None:
        program = t.programs[_PROGRAM[type(fill)] + "_edges"]
    else:
        program = fill_program(t.programs, fill, wire=wire is not None, asset=surface.asset,
                               vertex_color=vertex_color, hatch=surface.hatch, carried=carried)
    release = set_fill_uniforms(t.ctx, program, t.view, fill, light, asset=surface.asset, hatch=surface.hatch)
    if wire is not None:
        release += bind_wire_texture(t.ctx, program, wire)
    if sides is not None:
        release += bind_wire_sides(t.ctx, program, sides)
    ink = carried if carried is not None and isinstance(carried.style, TextureSilhouette) else None
    if ink is not None:
        bind_folded_ink(t, program, ink)
    elif carried is not None:
        bind_gbuffer_output(t, prepared, program)
    depth_only = isinstance(fill, NoFill)
    look = t.gpu.appearance() if surface.asset else None
    hidden = _back_faces_hidden(t, prepared, surface, look)
    tested = not hidden and _back_faces_tested(t, surface, look, wire, carried)
    state = GLState(depth_func="<", depth_write=surface.writes_depth,
                    color_write=not (depth_only and wire is None), blend=depth_only and wire is not None,
                    polygon_offset=(surface.offset.factor, surface.offset.units),
                    cull="back" if hidden or tested else "none")
    with t.state(state):
        if look is not None:
            masked = None
            if look.masked:  # MASK materials only: the discard costs the early depth test
                masked = fill_program(t.programs, fill, wire=wire is not None, asset=True,
                                      vertex_color=vertex_color, mask=True)
                release += set_fill_uniforms(t.ctx, masked, t.view, fill, light, asset=True)
                if wire is not None:
                    release += bind_wire_texture(t.ctx, masked, wire)
            look.draw(program, surface.smoothing, lambda: prepared.shading_normals(surface.smoothing), masked=masked)
        elif ink is not None:
            soup = surface_buffer(t, prepared, surface)
            draw_in_scenes(t.gpu.surface_ink_vao(program, soup, prepared.features.vertex_normals), t.gpu.face_count)
        else:
            # the wire texture and the inked sides read the corner from gl_VertexID: a soup
            corners = wire is not None or sides is not None
            draw_in_scenes(t.gpu.surface_vao(program, surface_buffer(t, prepared, surface), corners=corners),
                           t.gpu.face_count)
    if tested:  # the back faces that may show past the front ones just drawn
        grid = build_grid(t)
        backs = t.programs[_PROGRAM[type(fill)] + "_backs" + ("" if sides is None else "_edges")]
        release += set_fill_uniforms(t.ctx, backs, t.view, fill, light)
        if sides is not None:
            release += bind_wire_sides(t.ctx, backs, sides)
        bind_back_face_test(t, backs, grid)
        with t.state(back_state(state)):
            draw_in_scenes(t.gpu.surface_vao(backs, surface_buffer(t, prepared, surface), corners=sides is not None),
                           t.gpu.face_count)
    for obj in release:
        obj.release()


def draw_in_scenes(vao: moderngl.VertexArray, faces: int) -> None:
    """Draw the ``faces`` triangles of ``vao`` in face order, in runs of about
    :data:`SCENE_FACES` with a ``glFlush`` after each: llvmpipe bins a draw's triangles on
    the calling thread and rasterises only what a flush hands its threads, so one draw is
    binned whole before any pixel is shaded; in runs, its threads shade one run while this
    thread bins the next. The same triangles in the same order (the fill shaders read no
    ``gl_PrimitiveID``), so the same pixels. The draws let go of the GIL."""
    runs = max(1, min(MAX_SCENES, -(-faces // SCENE_FACES)))
    step = 3 * -(-faces // runs)
    # moderngl binds the program and the vertex array (drawing nothing); the draws go
    # through ctypes, without the GIL: the caller's other threads run while this one bins
    draw = raw.draw_triangles if vao.index_buffer is None else raw.draw_indexed_triangles
    vao.render(moderngl.TRIANGLES, vertices=0)
    for first in range(0, 3 * faces, step):
        draw(min(step, 3 * faces - first), first)
        raw.flush()


def _back_faces_tested(t: PassTarget, surface: SurfacePlan, look: GpuAppearance | None, wire: Ink | None,
                       carried: SilhouettePass | None) -> bool:
    """Whether the back faces are drawn after the front faces, only those that may show
    (:mod:`renderer.raster.passes.back_faces`): a fill of one of the plain programs with
    depth writes on a target whose depth the test can read."""
    return (t.depth is not None and surface.writes_depth and look is None and wire is None and carried is None
            and type(surface.fill) in _PROGRAM)


def _back_faces_hidden(t: PassTarget, prepared: PreparedMesh, surface: SurfacePlan,
                       look: GpuAppearance | None) -> bool:
    """Whether no back face can show: a closed, outward-wound surface seen from outside
    (every sample a back face covers, a nearer front face covers too), filled with depth
    writes, no texel discarded (a MASK material would open holes). Culling back faces then
    changes no pixel and saves their rasterisation. The texture wireframe's pass is left as
    it was."""
    if not surface.writes_depth or surface.method == "texture_wireframe" or (look is not None and look.masked):
        return False
    return prepared.closed_outward and sphere_ahead(t.view, prepared.center, prepared.radius)


def set_fill_uniforms(
    ctx: moderngl.Context, program: moderngl.Program, view: View, fill: Fill, light: np.ndarray,
    *, asset: bool = False, hatch: HatchPlan | None = None,
) -> list[moderngl.Texture]:
    """Uniforms of the fill program; returns textures to release after drawing. ``asset``:
    the program takes its color from the asset (the fill's colors become tints/profiles);
    ``hatch``: the bands of a hatch fill."""
    write_matrix(program, "u_mvp", view.mvp)
    if "u_view" in program:
        write_matrix(program, "u_view", view.view)
    if "u_light" in program:
        uniform(program, "u_light").value = tuple(float(x) for x in light)
    release: list[moderngl.Texture] = []
    if isinstance(fill, (FlatFill, LambertFill)):
        if not asset:
            uniform(program, "u_color").value = rgba(fill.color)
        if isinstance(fill, LambertFill):
            uniform(program, "u_ambient").value = fill.ambient
    elif isinstance(fill, GoochFill) and asset:
        uniform(program, "u_cool_base").value = rgba(fill.cool)[:3]
        uniform(program, "u_warm_base").value = rgba(fill.warm)[:3]
        uniform(program, "u_tint").value = (fill.alpha, fill.beta)
    elif isinstance(fill, GoochFill):
        cool, warm = gooch_tints(fill)
        uniform(program, "u_cool").value = tuple(cool)
        uniform(program, "u_warm").value = tuple(warm)
        uniform(program, "u_alpha").value = rgba(fill.color)[3]
    elif isinstance(fill, ToonFill):
        release = bind_toon(ctx, program, fill, view.orthographic, profile=asset)
    elif isinstance(fill, HatchFill) and hatch is not None:
        bind_hatch(program, hatch)
    return release

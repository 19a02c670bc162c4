"""Shader sources: ``#include`` resolution, ``#define`` injection, the program registry.

Sources live in the ``shaders`` package (``importlib.resources``). ``#include "x.glsl"`` on
its own line splices ``shaders/include/x.glsl``; a ``#line`` directive after each splice
keeps compiler messages pointing at the right file and line (source numbers are mapped back
to file names in :class:`ShaderError`).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources

import moderngl

from renderer.errors import ShaderError
from renderer.types import Matrix4

_INCLUDE = re.compile(r'^\s*#include\s+"([^"]+)"\s*$')
_LOG_LOCATION = re.compile(r"\b(\d+):(\d+)\((\d+)\)")


@dataclass(frozen=True)
class ProgramSpec:
    vertex: str
    fragment: str
    geometry: str | None = None
    defines: tuple[tuple[str, str], ...] = ()


_FILLS = {"flat": "flat.frag", "lambert": "lambert.frag", "toon": "toon.frag",
          "gooch": "gooch.frag", "depth": "depth_only.frag"}
_WIRE_TEXTURE = (("WIRE_TEXTURE", "1"),)
_WIRE_EDGES = (("WIRE_EDGES", "1"),)
_ASSET = (("ASSET_COLOR", "1"),)
_MASK = (("ALPHA_MASK", "1"),)
_VERTEX_COLOR = (("VERTEX_COLOR", "1"),)
_SILHOUETTE = (("SILHOUETTE_TEXTURE", "1"),)
_GBUFFER = (("IMAGE_SPACE_GBUFFER", "1"),)
_BACKS = (("BACK_FACE_TEST", "1"),)
_HATCH = ("screen", "object")


def _depth_max(name: str, block: int) -> dict[str, ProgramSpec]:
    """``name`` (and ``name_ms2``, ``name_ms4``: the MSAA sample counts a request can ask
    for): the farthest depth of each ``block`` x ``block`` pixels (``depth_max.frag``)."""
    specs = {name: ProgramSpec("fullscreen.vert", "depth_max.frag", defines=(("BLOCK", str(block)),))}
    for n in (2, 4):
        specs[f"{name}_ms{n}"] = ProgramSpec("fullscreen.vert", "depth_max.frag",
                                             defines=(("BLOCK", str(block)), ("MULTISAMPLE", str(n))))
    return specs


_LIT = ("flat", "lambert", "toon", "gooch")  # the fills that can show an asset's colors

# Every program, listed once; compiled at worker start. ``fill_<mode>`` shades the surface;
# ``fill_<mode>_wire`` is the same with the 1D-texture wireframe compiled in, ``_edges`` with the
# polygon-offset wireframe's edges inked in the fill (wire_edges.glsl); ``_asset`` takes
# the color from the asset (material, texture) instead of a uniform, ``_vc`` times its vertex
# colors (compiled in only for meshes that have them: two varyings less otherwise); ``_mask``
# adds the alphaMode MASK discard (only MASK materials are drawn with it); ``_sil`` folds the
# sphere-map silhouette (``silhouette.method = texture``) into the fill's own pass; ``_gbuf``
# writes the image-space silhouette's G-buffer as a second output; ``_backs`` draws only the
# back faces that may show past the front ones (a geometry shader tests each).
PROGRAMS: dict[str, ProgramSpec] = {
    **{f"fill_{mode}": ProgramSpec("surface.vert", frag) for mode, frag in _FILLS.items()},
    **{f"fill_{mode}_wire": ProgramSpec("surface.vert", frag, defines=_WIRE_TEXTURE)
       for mode, frag in _FILLS.items()},
    **{f"fill_{mode}_edges": ProgramSpec("surface.vert", _FILLS[mode], defines=_WIRE_EDGES) for mode in _LIT},
    **{f"fill_{mode}_asset{vc}{mask}{wire}": ProgramSpec("surface.vert", _FILLS[mode],
                                                        defines=_ASSET + vc_defs + mask_defs + wire_defs)
       for mode in _LIT
       for vc, vc_defs in (("", ()), ("_vc", _VERTEX_COLOR))
       for mask, mask_defs in (("", ()), ("_mask", _MASK))
       for wire, wire_defs in (("", ()), ("_wire", _WIRE_TEXTURE))},
    **{f"fill_{mode}_sil": ProgramSpec("surface.vert", _FILLS[mode], defines=_SILHOUETTE) for mode in _LIT},
    **{f"fill_{mode}_wire_sil": ProgramSpec("surface.vert", _FILLS[mode], defines=_WIRE_TEXTURE + _SILHOUETTE)
       for mode in _LIT},
    **{f"fill_{mode}_gbuf": ProgramSpec("surface.vert", _FILLS[mode], defines=_GBUFFER) for mode in _LIT},
    # the back faces that may show past the front ones (renderer/raster/passes/back_faces.py)
    **{f"fill_{mode}_backs": ProgramSpec("surface.vert", frag, "back_faces.geom", defines=_BACKS)
       for mode, frag in _FILLS.items()},
    **{f"fill_{mode}_backs_edges": ProgramSpec("surface.vert", _FILLS[mode], "back_faces.geom",
                                               defines=_BACKS + _WIRE_EDGES) for mode in _LIT},
    **_depth_max("depth_grid", 4),  # level 0 of its max-depth grid (back_faces.CELL)
    "depth_grid_reduce": ProgramSpec("fullscreen.vert", "depth_grid_reduce.frag"),
    # Hatch fills: tone from lines fixed to the image or to the model (renderer/raster/passes/hatch.py).
    **{f"fill_hatch_{space}": ProgramSpec("hatch.vert", f"hatch_{space}.frag") for space in _HATCH},
    **{f"fill_hatch_{space}_wire": ProgramSpec("hatch.vert", f"hatch_{space}.frag", defines=_WIRE_TEXTURE)
       for space in _HATCH},
    "lines": ProgramSpec("lines.vert", "lines.frag", "lines.geom"),
    # the same without discard, for line passes that blend and write no depth or stencil
    "lines_blend": ProgramSpec("lines.vert", "lines.frag", "lines.geom", defines=(("BLEND_ONLY", "1"),)),
    "lines_level": ProgramSpec("lines.vert", "lines_level.frag", "lines.geom"),  # hidden lines by level
    "peel": ProgramSpec("item.vert", "peel.frag"),
    "stroke": ProgramSpec("stroke.vert", "stroke.frag"),  # styled strokes from the vector drawing  # depth layers with face ids (occlusion levels)
    "item": ProgramSpec("item.vert", "item.frag"),  # face ids per pixel, for SVG visibility
    # its back faces that may show past its front ones (renderer/gl/item_buffer.py)
    "item_backs": ProgramSpec("item.vert", "item.frag", "item_backs.geom"),
    # Silhouette passes (renderer/raster/passes/silhouette*.py, image_space.py).
    "silhouette_texture": ProgramSpec("silhouette_texture.vert", "silhouette_texture.frag"),
    "silhouette_hull": ProgramSpec("silhouette_hull.vert", "silhouette_hull.frag"),
    "image_space_gbuffer": ProgramSpec("surface.vert", "image_space_gbuffer.frag"),
    "image_space_cracks": ProgramSpec("fullscreen.vert", "image_space_cracks.frag"),
    # the farthest depth per tile, for the line passes' occlusion test (renderer/raster/passes/occlusion.py)
    **_depth_max("occlusion_tiles", 8),  # occlusion.TILE
    "image_space_ink": ProgramSpec("image_space_ink.vert", "image_space_ink.frag", "image_space_ink.geom"),
}


def _read(name: str) -> str:
    root = resources.files("shaders")
    path = root.joinpath(name) if "/" not in name else root.joinpath(*name.split("/"))
    try:
        return path.read_text(encoding="utf-8")
    except (FileNotFoundError, IsADirectoryError) as exc:
        raise ShaderError(f"shader file not found: shaders/{name}") from exc


def preprocess(
    name: str, defines: Mapping[str, str | int | float] | None = None
) -> tuple[str, list[str]]:
    """Source of ``name`` with includes spliced and ``defines`` inserted after ``#version``.

    Returns
    -------
    (source, files): ``files[i]`` is the file that ``#line`` source number ``i`` stands for.
    """
    files: list[str] = [name]
    out: list[str] = []

    def splice(file: str, number: int, stack: tuple[str, ...]) -> None:
        for lineno, line in enumerate(_read(file).splitlines(), start=1):
            match = _INCLUDE.match(line)
            if match is None:
                out.append(line)
                if line.lstrip().startswith("#version") and not stack and defines:
                    out.extend(f"#define {key} {value}" for key, value in defines.items())
                    out.append(f"#line {lineno + 1} {number}")
                continue
            include = f"include/{match.group(1)}"
            if include in stack or include == file:
                chain = " -> ".join((*stack, file, include))
                raise ShaderError(f"include cycle: {chain}")
            files.append(include)
            child = len(files) - 1
            out.append(f"#line 1 {child}")
            splice(include, child, (*stack, file))
            out.append(f"#line {lineno + 1} {number}")

    splice(name, 0, ())
    return "\n".join(out) + "\n", files


def _name_locations(log: str, files: list[str]) -> str:
    def repl(match: re.Match[str]) -> str:
        number = int(match.group(1))
        file = files[number] if number < len(files) else f"source {number}"
        return f"{file}:{match.group(2)}({match.group(3)})"

    return _LOG_LOCATION.sub(repl, log)


def compile_program(ctx: moderngl.Context, spec: ProgramSpec) -> moderngl.Program:
    stages = {"vertex_shader": spec.vertex, "fragment_shader": spec.fragment}
    if spec.geometry is not None:
        stages["geometry_shader"] = spec.geometry
    sources: dict[str, str] = {}
    file_maps: dict[str, list[str]] = {}
    for stage, file in stages.items():
        sources[stage], file_maps[stage] = preprocess(file, dict(spec.defines))
    try:
        return ctx.program(
            vertex_shader=sources["vertex_shader"], fragment_shader=sources["fragment_shader"],
            geometry_shader=sources.get("geometry_shader"),
        )
    except moderngl.Error as exc:
        # moderngl titles each failing stage's log with the stage name ("fragment_shader");
        # each stage numbers its own sources, so map each section with its own file list.
        message = str(exc)
        for stage, files in file_maps.items():
            head, sep, tail = message.partition(stage)
            if sep:
                message = head + sep + _name_locations(tail, files)
        raise ShaderError(f"compiling {', '.join(stages.values())} failed:\n{message}") from exc


class ProgramRegistry:
    """Compiled programs of one context, by name."""

    def __init__(self, ctx: moderngl.Context) -> None:
        self._programs = {name: compile_program(ctx, spec) for name, spec in PROGRAMS.items()}

    def __getitem__(self, name: str) -> moderngl.Program:
        return self._programs[name]

    def release(self) -> None:
        for program in self._programs.values():
            program.release()


def uniform(program: moderngl.Program, name: str) -> moderngl.Uniform:
    """``program[name]`` as the uniform it is (moderngl types members as a union)."""
    member = program[name]
    if not isinstance(member, moderngl.Uniform):
        raise ShaderError(f"{name} is not a uniform of this program")
    return member


def write_matrix(program: moderngl.Program, name: str, m: Matrix4) -> None:
    """Upload the row-major square ``m`` ((4, 4) or (3, 3)) to the matrix uniform ``name``
    (GL reads columns)."""
    uniform(program, name).write(m.T.astype("f4").tobytes())

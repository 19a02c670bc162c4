"""Test assets with appearance (materials, textures, vertex colors, parts), made here.

Import as ``from assetgen import two_material_glb`` (``tests/`` is on ``sys.path``). GLB/glTF and
PLY come from trimesh's exporters, then the glTF JSON is edited where trimesh writes less than
the test needs (samplers, extensions, exact factors); OBJ and MTL are written by hand, so a
reader bug cannot hide behind a matching exporter bug. Each builder documents what it wrote,
so tests compare against these constants, not against a second reading.

UVs here are in glTF's convention (v down, (0, 0) the top-left pixel), as ``Mesh.corner_uv``;
trimesh's ``TextureVisuals`` takes v up, so builders flip on the way in.
"""

from __future__ import annotations

import io
import json
import struct
import zipfile
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import PIL.Image
import trimesh
from numpy.typing import NDArray
from trimesh.visual.material import PBRMaterial
from trimesh.visual.texture import TextureVisuals

WHITE = (255, 255, 255, 255)
BLACK = (0, 0, 0, 255)
RED_FACTOR = (204 / 255, 51 / 255, 102 / 255, 1.0)  # 8-bit exact: trimesh's exporter rounds to 1/255
PLY_COLORS = np.array(  # one RGBA per cube corner, index = 4x + 2y + z as CUBE_CORNERS
    [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 0, 255],
        [255, 0, 255, 128],
        [0, 255, 255, 255],
        [10, 20, 30, 255],
        [250, 240, 230, 0],
    ],
    dtype=np.uint8,
)
CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
QUAD_UV = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])  # glTF convention
QUAD_FACES = np.array([[0, 1, 2], [0, 2, 3]])


def pbr(**fields: Any) -> PBRMaterial:
    """A trimesh PBRMaterial (its constructor is untyped)."""
    material: PBRMaterial = PBRMaterial(**fields)  # type: ignore[no-untyped-call]
    return material


def export(geometry: trimesh.Trimesh | trimesh.Scene, file_type: str, **options: Any) -> bytes:
    """One file exported by trimesh, as bytes."""
    out = geometry.export(file_type=file_type, **options)
    assert isinstance(out, bytes | str)
    return out.encode() if isinstance(out, str) else out


def moved(x: float, y: float = 0.0, z: float = 0.0) -> NDArray[np.float64]:
    """(4, 4) translation."""
    matrix = np.eye(4)
    matrix[:3, 3] = x, y, z
    return matrix


def checker(size: int = 8, cells: int = 2, a: tuple[int, ...] = WHITE, b: tuple[int, ...] = BLACK) -> NDArray[np.uint8]:
    """(size, size, 4) uint8 RGBA checkerboard of ``cells`` x ``cells`` squares, ``a`` at top left."""
    square = np.arange(size) * cells // size
    odd = (square[:, None] + square[None, :]) % 2 == 1
    return np.where(odd[..., None], np.array(b, np.uint8), np.array(a, np.uint8))


def png(pixels: NDArray[np.uint8]) -> bytes:
    """PNG bytes of (h, w, 4) RGBA pixels."""
    out = io.BytesIO()
    PIL.Image.fromarray(pixels, "RGBA").save(out, format="PNG")
    return out.getvalue()


def quad(z: float = 0.0) -> trimesh.Trimesh:
    """The unit square at height ``z``, corners (0,0) (1,0) (1,1) (0,1), two triangles."""
    vertices = np.c_[QUAD_UV[:, 0], QUAD_UV[:, 1], np.full(4, z)]
    return trimesh.Trimesh(vertices, QUAD_FACES, process=False)


def textured(mesh: trimesh.Trimesh, uv: NDArray[np.float64], material: PBRMaterial) -> trimesh.Trimesh:
    """``mesh`` with per-vertex ``uv`` given in glTF convention (flipped to trimesh's v up)."""
    flipped = np.c_[uv[:, 0], 1.0 - uv[:, 1]]
    mesh.visual = TextureVisuals(uv=flipped, material=material)  # type: ignore[no-untyped-call]
    return mesh


def two_material_scene() -> trimesh.Scene:
    """Node ``checker_quad``: the quad with a 2 x 2 ``checker(8)`` texture, white factor;
    node ``red_box`` (child of it, moved to x = 3): a 2-unit box, flat ``RED_FACTOR``."""
    image = PIL.Image.fromarray(checker(8), "RGBA")
    board = textured(quad(), QUAD_UV, pbr(name="checker", baseColorTexture=image))
    box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    box.visual = TextureVisuals(material=pbr(name="red", baseColorFactor=RED_FACTOR))  # type: ignore[no-untyped-call]
    scene = trimesh.Scene()
    scene.add_geometry(board, node_name="checker_quad", geom_name="board")
    scene.add_geometry(box, node_name="red_box", geom_name="box", parent_node_name="checker_quad", transform=moved(3.0))
    return scene


def two_material_glb() -> bytes:
    """:func:`two_material_scene` as GLB."""
    return export(two_material_scene(), "glb")


def edit_glb(glb: bytes, edit: Callable[[dict[str, Any]], None]) -> bytes:
    """``glb`` with its JSON chunk changed in place by ``edit``; the binary chunk untouched."""
    (length,) = struct.unpack_from("<I", glb, 12)
    doc = json.loads(glb[20 : 20 + length])
    edit(doc)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    rest = glb[20 + length :]
    return (
        struct.pack("<4sII", b"glTF", 2, 20 + len(text) + len(rest))
        + struct.pack("<II", len(text), 0x4E4F534A)
        + text
        + rest
    )


def material_named(doc: dict[str, Any], name: str) -> dict[str, Any]:
    """The glTF material called ``name``."""
    found: dict[str, Any] = next(m for m in doc["materials"] if m.get("name") == name)
    return found


def texture_info(doc: dict[str, Any], material: str) -> dict[str, Any]:
    """The ``baseColorTexture`` object of the material called ``material``."""
    info: dict[str, Any] = material_named(doc, material)["pbrMetallicRoughness"]["baseColorTexture"]
    return info


def use_extension(doc: dict[str, Any], name: str) -> None:
    doc["extensionsUsed"] = sorted({*doc.get("extensionsUsed", []), name})


def masked_glb(cutoff: float = 0.3) -> tuple[bytes, NDArray[np.uint8]]:
    """The textured quad alone, ``alphaMode`` MASK with ``alphaCutoff`` ``cutoff``; its texture's
    left half has alpha 0, the right half 255. Returns the GLB and the texture."""
    pixels = checker(8)
    pixels[:, :4, 3] = 0
    image = PIL.Image.fromarray(pixels, "RGBA")
    material = pbr(name="leaf", baseColorTexture=image, alphaMode="MASK", alphaCutoff=cutoff)
    return export(trimesh.Scene(textured(quad(), QUAD_UV, material)), "glb"), pixels


def vertex_colored_ply() -> bytes:
    """A 2-unit cube (12 faces) whose corner at ``CORNERS[i]`` has color ``PLY_COLORS[i]``."""
    box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    box.visual = trimesh.visual.ColorVisuals(box, vertex_colors=PLY_COLORS[corner_index(box.vertices)])
    return export(box, "ply")


def corner_index(points: NDArray[np.floating[Any]]) -> NDArray[np.int64]:
    """Index into ``CORNERS`` of each (n, 3) cube corner: 4x + 2y + z over {-1, 1}."""
    positive = np.asarray(points) > 0
    index: NDArray[np.int64] = positive @ np.array([4, 2, 1])
    return index


def face_colored_ply() -> tuple[bytes, NDArray[np.uint8]]:
    """A 2-unit cube whose face ``i`` has the returned (12, 4) uint8 color."""
    box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    colors = np.c_[np.arange(12) * 20, 255 - np.arange(12) * 20, np.full(12, 7), np.full(12, 255)].astype(np.uint8)
    box.visual = trimesh.visual.ColorVisuals(box, face_colors=colors)
    return export(box, "ply", encoding="ascii"), colors


OBJ_TEXT = """\
mtllib model.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
o table
g top
usemtl wood
f 5/1 6/2 7/3 8/4
g legs
usemtl paint
f 1 2 6 5
o chair
g seat
usemtl paint
f 2 3 7 6
"""
MTL_TEXT = """\
newmtl wood
Kd 0.5 0.25 1
map_Kd textures/checker.png
newmtl paint
Kd 0.2 0.4 0.6
d 0.5
"""
OBJ_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)  # as written: v up


def obj_zip(*, texture: bool = True, folder: str = "") -> bytes:
    """A zip of ``model.obj`` (parts table/top: 2 ``wood`` textured triangles at z = 1,
    table/legs and chair/seat: 2 ``paint`` triangles each), ``model.mtl`` and
    ``textures/checker.png`` (``checker(8)``; left out when ``texture`` is False), all under
    ``folder``."""
    files = {"model.obj": OBJ_TEXT.encode(), "model.mtl": MTL_TEXT.encode()}
    if texture:
        files["textures/checker.png"] = png(checker(8))
    return zip_files({f"{folder}{name}": data for name, data in files.items()})


def gltf_zip(folder: str = "scene/") -> bytes:
    """:func:`two_material_scene` as ``model.gltf`` with its ``.bin`` buffers and its texture
    as ``textures/checker.png`` (a file, not a buffer view), all under ``folder``."""
    files = trimesh.exchange.gltf.export_gltf(two_material_scene())  # type: ignore[no-untyped-call]
    doc = json.loads(files.pop("model.gltf"))
    doc["images"] = [{"uri": "textures/checker.png", "mimeType": "image/png"}]
    files["model.gltf"] = json.dumps(doc).encode()
    files["textures/checker.png"] = png(checker(8))
    return zip_files({f"{folder}{name}": bytes(data) for name, data in files.items()})


def zip_files(members: dict[str, bytes]) -> bytes:
    """A deflated zip archive of ``members`` (name -> content)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, content in members.items():
            archive.writestr(name, content)
    return buffer.getvalue()


def zip_with(entries: Sequence[tuple[zipfile.ZipInfo | str, bytes]]) -> bytes:
    """A zip of raw entries: ``ZipInfo`` objects keep their exact name and attributes."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for info, content in entries:
            archive.writestr(info, content)
    return buffer.getvalue()


def grid_glb(faces: int, *, texture_side: int | None = None, uv: bool = True) -> bytes:
    """A wavy grid of about ``faces`` triangles, for the parse benchmark: with ``uv`` it has UVs
    and, given ``texture_side``, a noise PNG texture of that many pixels a side (incompressible:
    about ``4 * side**2`` bytes), else one flat material; without ``uv`` neither."""
    side = int(np.sqrt(faces / 2)) + 1
    u, v = np.meshgrid(np.linspace(0, 1, side), np.linspace(0, 1, side))
    vertices = np.c_[u.ravel(), v.ravel(), 0.1 * np.sin(8 * u.ravel()) * np.cos(8 * v.ravel())]
    ids = np.arange(side * side).reshape(side, side)
    a, b, c, d = ids[:-1, :-1].ravel(), ids[:-1, 1:].ravel(), ids[1:, 1:].ravel(), ids[1:, :-1].ravel()
    grid = trimesh.Trimesh(vertices, np.r_[np.c_[a, b, c], np.c_[a, c, d]], process=False)
    if uv and texture_side is not None:
        noise = np.random.default_rng(0).integers(0, 256, (texture_side, texture_side, 4), dtype=np.uint8)
        image = PIL.Image.fromarray(noise, "RGBA")
        grid = textured(grid, np.c_[u.ravel(), v.ravel()], pbr(name="noise", baseColorTexture=image))
    elif uv:
        grid = textured(grid, np.c_[u.ravel(), v.ravel()], pbr(name="flat", baseColorFactor=RED_FACTOR))
    return export(trimesh.Scene(grid), "glb")


THREEMF_BASE = [(220, 40, 40, 255), (40, 160, 60, 255)]  # the box's base materials
THREEMF_GROUP = [(250, 200, 0, 255), (0, 90, 220, 255), (240, 240, 240, 255)]  # the quad's color group


def colored_3mf() -> tuple[bytes, list[tuple[int, int, int, int]], list[tuple[int, ...]]]:
    """A 3MF written by hand (trimesh's exporter writes no colors): object ``box`` (a 2-unit
    box, faces 0..5 base material 0, the rest base material 1 by the object's default) and
    object ``quad`` (the unit square at z = 2, a color group: corners colored per vertex,
    vertex i -> entry i % 3). Returns the file, the box's per-face and the quad's per-corner
    colors (face-major)."""
    box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    square = quad(2.0)

    def mesh_xml(mesh: trimesh.Trimesh, triangle: Callable[[int, NDArray[np.int64]], str]) -> str:
        vertices = "".join(f'<vertex x="{x!r}" y="{y!r}" z="{z!r}"/>' for x, y, z in mesh.vertices.tolist())
        triangles = "".join(triangle(i, f) for i, f in enumerate(np.asarray(mesh.faces)))
        return f"<mesh><vertices>{vertices}</vertices><triangles>{triangles}</triangles></mesh>"

    def box_triangle(i: int, f: NDArray[np.int64]) -> str:
        own = ' pid="1" p1="0"' if i < 6 else ""  # the rest take the object's pid/pindex
        return f'<triangle v1="{f[0]}" v2="{f[1]}" v3="{f[2]}"{own}/>'

    def quad_triangle(i: int, f: NDArray[np.int64]) -> str:
        return (f'<triangle v1="{f[0]}" v2="{f[1]}" v3="{f[2]}" pid="2" '
                f'p1="{f[0] % 3}" p2="{f[1] % 3}" p3="{f[2] % 3}"/>')

    def hex_color(c: tuple[int, ...]) -> str:
        return "#" + "".join(f"{v:02X}" for v in c)

    model = (
        '<?xml version="1.0" encoding="UTF-8"?>'
        '<model unit="millimeter" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02" '
        'xmlns:m="http://schemas.microsoft.com/3dmanufacturing/material/2015/02"><resources>'
        '<basematerials id="1">' + "".join(f'<base name="m{i}" displaycolor="{hex_color(c)}"/>'
                                           for i, c in enumerate(THREEMF_BASE)) + "</basematerials>"
        '<m:colorgroup id="2">' + "".join(f'<m:color color="{hex_color(c)}"/>' for c in THREEMF_GROUP) + "</m:colorgroup>"
        f'<object id="3" name="box" type="model" pid="1" pindex="1">{mesh_xml(box, box_triangle)}</object>'
        f'<object id="4" name="quad" type="model">{mesh_xml(square, quad_triangle)}</object>'
        '</resources><build><item objectid="3"/><item objectid="4"/></build></model>'
    )
    files = {
        "[Content_Types].xml": b'<?xml version="1.0" encoding="UTF-8"?><Types xmlns="http://schemas.openxmlformats.org/'
        b'package/2006/content-types"><Default Extension="rels" ContentType="application/vnd.openxmlformats-package.'
        b'relationships+xml"/><Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-'
        b'3dmodel+xml"/></Types>',
        "_rels/.rels": b'<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.openxmlformats.org/'
        b'package/2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.'
        b'microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>',
        "3D/3dmodel.model": model.encode(),
    }
    box_colors = [THREEMF_BASE[0] if i < 6 else THREEMF_BASE[1] for i in range(len(box.faces))]
    quad_colors = [THREEMF_GROUP[v % 3] for v in np.asarray(square.faces).ravel().tolist()]
    return zip_files(files), box_colors, quad_colors

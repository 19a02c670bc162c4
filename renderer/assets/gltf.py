"""What trimesh does not keep of a glTF/GLB, read from its JSON: materials exactly as written
(factors as floats, alpha mode and cutoff, ``KHR_materials_unlit``), each base color
texture's sampler, ``texCoord`` and ``KHR_texture_transform``, and nodes as part names.

trimesh still parses geometry, UVs, ``COLOR_0`` and the images. To know which glTF material
each trimesh geometry carries, the JSON handed to trimesh names every material by its index
(:func:`tag_materials`); :meth:`GltfLook.material` reads the index back.
"""

from __future__ import annotations

import json
import math
import struct
from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np
import PIL.Image
import trimesh

from renderer.assets.materials import AlphaMode, Material
from renderer.assets.resolver import UploadResolver
from renderer.assets.textures import Filter, Sampler, Texture, UVTransform, Wrap
from renderer.assets.trimesh_look import material_from_trimesh
from renderer.errors import MeshError

Json = dict[str, Any]

_GLB_MAGIC = b"glTF"
_JSON_CHUNK = 0x4E4F534A
_TAG = "inkmesh-material-"
_MAG_FILTERS = (Filter.NEAREST, Filter.LINEAR)
_SPECULAR_GLOSSINESS = "KHR_materials_pbrSpecularGlossiness"


def read_document(data: bytes, fmt: str) -> Json:
    """The glTF JSON of a ``.gltf`` text or a GLB's JSON chunk.

    Raises
    ------
    MeshError
        Not a GLB container, or not valid JSON.
    """
    label = "GLB" if fmt == "glb" else "glTF"
    text = _glb_json(data) if fmt == "glb" else data
    try:
        doc = json.loads(text)
    except ValueError as exc:
        raise MeshError(f"could not parse the file as {label}: not valid JSON ({exc})") from exc
    if not isinstance(doc, dict):
        raise MeshError(f"could not parse the file as {label}: its JSON is not an object")
    return doc


def tag_materials(data: bytes, fmt: str, doc: Json) -> bytes:
    """``data`` with every material named ``inkmesh-material-<index>``, for trimesh to parse."""
    materials = doc.get("materials")
    if not isinstance(materials, list) or not materials:
        return data
    tagged = dict(
        doc, materials=[dict(m, name=f"{_TAG}{i}") if isinstance(m, dict) else m for i, m in enumerate(materials)]
    )
    text = json.dumps(tagged, separators=(",", ":")).encode()
    if fmt == "gltf":
        return text
    text += b" " * (-len(text) % 4)  # chunks are 4-byte aligned, JSON padded with spaces
    (json_length,) = struct.unpack_from("<I", data, 12)
    rest = memoryview(data)[20 + json_length :]
    header = struct.pack("<4sII", _GLB_MAGIC, 2, 20 + len(text) + len(rest))
    return b"".join([header, struct.pack("<II", len(text), _JSON_CHUNK), text, rest])


def check_buffers(doc: Json, resolver: UploadResolver) -> None:
    """Every buffer that is not a ``data:`` URI must be a file of the upload.

    Raises
    ------
    MeshError
        Naming the first buffer that is not there.
    """
    buffers = doc.get("buffers", [])
    uris = [b.get("uri") for b in buffers if isinstance(b, dict)] if isinstance(buffers, list) else []
    for uri in uris:
        if not isinstance(uri, str) or uri.startswith("data:") or resolver.find(uri) is not None:
            continue
        if resolver.in_archive:
            raise MeshError(
                f"glTF file refers to an external buffer {uri!r} that is not in the archive; "
                "add it with a path relative to the .gltf"
            )
        raise MeshError(
            f"glTF file refers to an external buffer {uri!r}; embed its buffers (a .glb, or "
            "data: URIs) or upload a .zip holding the model and the files it references"
        )


class GltfLook:
    """Materials and part names of one glTF document, looked up for trimesh's geometries."""

    def __init__(self, doc: Json, resolver: UploadResolver) -> None:
        self.doc = doc
        self.resolver = resolver
        self.warnings: list[str] = []
        self._materials: dict[int, Material] = {}
        self._textures: dict[str, Texture] = {}  # one per texture and transform: decoded once

    def material(self, visual_material: object) -> Material | None:
        """The glTF material a trimesh material stands for, read once per index."""
        name = getattr(visual_material, "name", None)
        if not isinstance(name, str) or not name.startswith(_TAG):
            return None
        index = int(name.removeprefix(_TAG))
        if index not in self._materials:
            self._materials[index] = self._read_material(index, visual_material)
        return self._materials[index]

    def part(self, scene: trimesh.Scene, node: str, geometry: trimesh.Trimesh) -> str:
        """The glTF node's name (its index when unnamed). trimesh gives each primitive of a
        multi-primitive mesh a frame of its own under the node: those name the node."""
        if geometry.metadata.get("from_gltf_primitive"):
            parent = scene.graph.transforms.parents.get(node)
            if isinstance(parent, str) and parent != scene.graph.base_frame:
                return parent
        return node

    def _read_material(self, index: int, visual_material: object) -> Material:
        """Material ``index`` from the JSON; the image is the one trimesh opened for it."""
        raw = _item(self.doc, "materials", index)
        written = raw.get("name")
        name = written if isinstance(written, str) and written else f"material {index}"
        mode = raw.get("alphaMode", "OPAQUE")
        if not isinstance(mode, str) or mode not in AlphaMode.__members__:
            self.warnings.append(f"material {name!r} has an unknown alphaMode {mode!r}; drawn OPAQUE")
            mode = "OPAQUE"
        extensions = raw.get("extensions")
        extensions = extensions if isinstance(extensions, dict) else {}
        read = Material(
            name=name,
            alpha_mode=AlphaMode(mode),
            alpha_cutoff=_number(raw.get("alphaCutoff"), 0.5),
            unlit="KHR_materials_unlit" in extensions,
        )
        pbr = raw.get("pbrMetallicRoughness")
        if not isinstance(pbr, dict) and _SPECULAR_GLOSSINESS in extensions:
            # trimesh turns the old extension's diffuse factor and texture into base color
            converted = material_from_trimesh(visual_material, index)
            if converted is not None:
                return replace(read, base_color=converted.base_color, texture=converted.texture)
        pbr = pbr if isinstance(pbr, dict) else {}
        image = getattr(visual_material, "baseColorTexture", None)
        image = image if isinstance(image, PIL.Image.Image) else None
        texture = self._texture(name, pbr.get("baseColorTexture"), image)
        return replace(read, base_color=_rgba(pbr.get("baseColorFactor")), texture=texture)

    def _texture(self, material: str, info: object, image: PIL.Image.Image | None) -> Texture | None:
        """The material's base color texture, or None with a warning saying why."""
        if not isinstance(info, dict):
            return None
        texture = _item(self.doc, "textures", info.get("index"))
        source = _item(self.doc, "images", _image_index(texture))
        uri = source.get("uri")
        name = source.get("name") or (uri if isinstance(uri, str) and not uri.startswith("data:") else None)
        name = str(name or f"image {_image_index(texture)}")
        extensions = info.get("extensions")
        transform = extensions.get("KHR_texture_transform") if isinstance(extensions, dict) else None
        transform = transform if isinstance(transform, dict) else {}
        texcoord = transform.get("texCoord", info.get("texCoord", 0))
        if texcoord != 0:
            self.warnings.append(
                f"material {material!r} reads its texture through TEXCOORD_{texcoord}; only "
                "TEXCOORD_0 is read, so it keeps its flat color"
            )
            return None
        if image is None:
            if uri not in self.resolver.missing:  # a missing file already has its warning
                self.warnings.append(
                    f"texture {name!r} of material {material!r} could not be read (a format "
                    "Pillow does not decode, such as KTX2, or a broken file); the material keeps "
                    "its flat color"
                )
            return None
        key = json.dumps([info.get("index"), transform], sort_keys=True)
        if key not in self._textures:
            sampler = _sampler(_item(self.doc, "samplers", texture.get("sampler")))
            self._textures[key] = Texture.from_image(image, name, sampler=sampler, uv_transform=uv_transform(transform))
        return self._textures[key]


def uv_transform(extension: Mapping[str, object]) -> UVTransform:
    """(3, 3) float64 matrix of a ``KHR_texture_transform`` object: T(offset) R(rotation) S(scale).

    In glTF's UV space (v down) the rotation is ``[[c, s], [-s, c]]``: counter-clockwise as
    the UV map is drawn, as the sample model, three.js, Babylon.js and Blender read it (the
    GLSL listing in the extension has the opposite sign: KhronosGroup/glTF#1563).
    """
    ox, oy = _pair(extension.get("offset"), 0.0)
    sx, sy = _pair(extension.get("scale"), 1.0)
    r = _number(extension.get("rotation"), 0.0)
    c, s = math.cos(r), math.sin(r)
    translation = np.array([[1.0, 0.0, ox], [0.0, 1.0, oy], [0.0, 0.0, 1.0]])
    rotation = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    scale = np.diag([sx, sy, 1.0])
    matrix: UVTransform = translation @ rotation @ scale
    return matrix


def _glb_json(data: bytes) -> bytes:
    """The JSON chunk of a GLB container."""
    if len(data) < 20 or data[:4] != _GLB_MAGIC:
        raise MeshError("could not parse the file as GLB: it does not start with the 'glTF' magic")
    json_length, chunk_type = struct.unpack_from("<II", data, 12)
    if chunk_type != _JSON_CHUNK or 20 + json_length > len(data):
        raise MeshError("could not parse the file as GLB: its first chunk is not a complete JSON chunk")
    return data[20 : 20 + json_length]


def _item(doc: Json, key: str, index: object) -> Json:
    """``doc[key][index]`` when it is an object, else ``{}`` (absent or malformed)."""
    items = doc.get(key)
    if isinstance(index, int) and isinstance(items, list) and 0 <= index < len(items):
        item = items[index]
        if isinstance(item, dict):
            return item
    return {}


def _image_index(texture: Json) -> object:
    """The image a glTF texture shows: its ``source``, or an image extension's (webp)."""
    extensions = texture.get("extensions")
    if isinstance(extensions, dict):
        for ext in extensions.values():
            if isinstance(ext, dict) and isinstance(ext.get("source"), int):
                return ext["source"]
    return texture.get("source")


def _sampler(raw: Json) -> Sampler:
    """A glTF sampler; values outside the enums fall back to the defaults."""

    def wrap(key: str) -> Wrap:
        value = raw.get(key)
        return Wrap(value) if value in set(Wrap) else Wrap.REPEAT

    def filter_(key: str, allowed: tuple[Filter, ...], default: Filter) -> Filter:
        value = raw.get(key)
        return Filter(value) if value in allowed else default

    return Sampler(
        wrap_s=wrap("wrapS"),
        wrap_t=wrap("wrapT"),
        min_filter=filter_("minFilter", tuple(Filter), Filter.LINEAR_MIPMAP_LINEAR),
        mag_filter=filter_("magFilter", _MAG_FILTERS, Filter.LINEAR),
    )


def _number(value: object, default: float) -> float:
    ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    return float(value) if ok else default  # type: ignore[arg-type]


def _pair(value: object, default: float) -> tuple[float, float]:
    if isinstance(value, list) and len(value) == 2:
        return _number(value[0], default), _number(value[1], default)
    return default, default


def _rgba(value: object) -> tuple[float, float, float, float]:
    """A baseColorFactor, each component clipped to [0, 1]; white when absent or malformed."""
    if not isinstance(value, list) or len(value) != 4:
        return 1.0, 1.0, 1.0, 1.0
    r, g, b, a = (min(max(_number(x, 1.0), 0.0), 1.0) for x in value)
    return r, g, b, a

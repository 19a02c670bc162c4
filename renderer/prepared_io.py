"""A prepared mesh as bytes and back: versioned, checksummed, no pickle.

What :meth:`PreparedMesh.build` computes (the parsed :class:`~renderer.mesh.Mesh`, its
:class:`~renderer.features.MeshFeatures`, centroids, bounding sphere, manifold and material
boundary edges) is written once and read back by a process that does not hold the mesh, so
it does not parse and compute again. Layout, little-endian::

    0   8 bytes   MAGIC
    8   u32       FORMAT_VERSION (the layout; bumped by hand when it changes)
    12  u32       header length H
    16  u32       crc32 of the header
    20  u32       0
    24  H bytes   header, UTF-8 JSON (below); then zero padding to a multiple of ALIGN
    ..            the array region: each array's raw C-order bytes, each padded to ALIGN

The header holds ``schema`` (a digest of the field names and types of every class written:
adding, removing or retyping a field makes older entries stale without anyone remembering to
bump a number), ``key`` (the mesh's content hash), ``data_bytes`` (the array region's length),
``arrays`` (dtype, shape, offset in the region, length, and the crc32 of each ``BLOCK``
bytes of it: blocks are checked on all cores at once, zlib releasing the GIL) and ``tree``: the object as JSON in which
an array is ``{"$a": index}``, an enum ``{"$e": class, "v": value}``, a dataclass
``{"$d": class, "f": {field: value}}`` and a tuple a JSON list. Only the classes in
``_CLASSES`` are ever built, through their constructors (a dataclass's own checks run), so an
entry can hold data but never code. Fields whose name starts with ``_`` are per-process
caches (``PreparedMesh._smoothed``) and are not written; a :class:`Texture` is written as its
decoded pixels. Cached properties (``face_neighbours``, ``intersections``) are made on first use,
as after a build.

Arrays read back are read-only views of the entry's buffer (no copy); every value is
bit-identical to the built one, so renders are byte-identical. :func:`decode` raises
:class:`EntryRejected` (with a ``reason``: ``"stale"`` or ``"corrupt"``) rather than return
anything it could not verify.
"""

from __future__ import annotations

import dataclasses
import enum
import hashlib
import json
import mmap
import os
import struct
import zlib
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Literal, cast

import numpy as np

from renderer.assets.materials import AlphaMode, Material
from renderer.assets.textures import Filter, Sampler, Texture, Wrap
from renderer.features import MeshFeatures
from renderer.mesh import Mesh
from renderer.prepared import PreparedMesh

MAGIC = b"INKPREP\0"
FORMAT_VERSION = 2  # 2: MeshFeatures.face_sides
ALIGN = 64
BLOCK = 4 * 2**20  # bytes per checksum
_PARALLEL_BYTES = 4 * BLOCK  # below this, checksums run in the calling thread
_PREFIX = struct.Struct("<8sIIII")
_CLASSES: dict[str, type] = {c.__name__: c for c in (
    PreparedMesh, Mesh, MeshFeatures, Material, Texture, Sampler, AlphaMode, Wrap, Filter)}

Buffer = bytes | bytearray | memoryview | mmap.mmap
Reason = Literal["stale", "corrupt"]


class EntryRejected(ValueError):
    """An entry that must not be served: ``reason`` ``"stale"`` (another version or schema)
    or ``"corrupt"`` (truncated, checksum mismatch, malformed, another mesh's)."""

    def __init__(self, reason: Reason, message: str) -> None:
        super().__init__(message)
        self.reason: Reason = reason


def schema_digest() -> str:
    """16 hex digits over ``FORMAT_VERSION`` and the name and annotated type of every field of
    every class an entry may hold (enums: their members)."""
    parts = [str(FORMAT_VERSION)]
    for name, cls in sorted(_CLASSES.items()):
        if issubclass(cls, enum.Enum):
            parts.append(f"{name}:" + ",".join(f"{m.name}={m.value!r}" for m in cls))
        else:
            parts.append(f"{name}:" + ",".join(f"{field}:{kind}" for field, kind in _fields(cls)))
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:16]


def _fields(cls: type) -> list[tuple[str, str]]:
    """(name, annotated type) of what an entry stores of ``cls``: its dataclass fields, or the
    attributes a class lists in ``FIELDS`` (MeshFeatures, whose lazy attribute is a property:
    its getter's return type)."""
    names: tuple[str, ...] | None = getattr(cls, "FIELDS", None)
    if names is None:
        return [(f.name, str(f.type)) for f in dataclasses.fields(cast(Any, cls))]
    hints: dict[str, Any] = dict(getattr(cls, "__annotations__", {}))
    out = []
    for name in names:
        kind = hints.get(name)
        if kind is None:
            getter = getattr(getattr(cls, name, None), "fget", None)
            kind = getattr(getter, "__annotations__", {}).get("return", "?")
        out.append((name, str(kind)))
    return out


def encode(prepared: PreparedMesh) -> list[memoryview]:
    """The entry of ``prepared`` as consecutive chunks (prefix and header, then each array
    and its padding): write them in order, or ``b"".join`` them. The arrays are not copied
    unless they are not C-contiguous."""
    arrays: list[np.ndarray] = []
    tree = _encode_value(prepared, arrays)
    contiguous = [np.ascontiguousarray(a) for a in arrays]
    specs: list[dict[str, Any]] = []
    offset = 0  # from the start of the array region
    for a, crcs in zip(contiguous, block_checksums([_raw(a) for a in contiguous]), strict=True):
        specs.append({"dtype": a.dtype.str, "shape": list(a.shape), "offset": offset, "nbytes": a.nbytes,
                      "crc32": crcs})
        offset = _aligned(offset + a.nbytes)
    header = json.dumps({"schema": schema_digest(), "key": prepared.mesh.content_hash, "data_bytes": offset,
                         "arrays": specs, "tree": tree}, separators=(",", ":"), sort_keys=True).encode()
    head = _PREFIX.pack(MAGIC, FORMAT_VERSION, len(header), zlib.crc32(header), 0) + header
    chunks = [memoryview(head + bytes(_aligned(len(head)) - len(head)))]
    for a in contiguous:
        chunks.append(_raw(a))
        chunks.append(memoryview(bytes(_aligned(a.nbytes) - a.nbytes)))
    return [c for c in chunks if c.nbytes]


def encoded_size(chunks: list[memoryview]) -> int:
    """Bytes of an encoded entry."""
    return sum(c.nbytes for c in chunks)


def decode(buffer: Buffer, *, key: str | None = None) -> PreparedMesh:
    """The prepared mesh in ``buffer`` (an entry :func:`encode` wrote), its arrays read-only
    views of ``buffer``; ``key`` the content hash it must be of.

    Raises
    ------
    EntryRejected
        ``"stale"``: another format version or field schema; ``"corrupt"``: anything that
        does not verify (length, checksums, structure, or the mesh of another key).
    """
    view = memoryview(buffer).cast("B")
    if view.nbytes < _PREFIX.size:
        raise EntryRejected("corrupt", f"entry is {view.nbytes} bytes, shorter than its prefix")
    magic, version, length, header_crc, _ = _PREFIX.unpack_from(view)
    if magic != MAGIC:
        raise EntryRejected("corrupt", "entry does not start with the prepared-mesh magic")
    if version != FORMAT_VERSION:
        raise EntryRejected("stale", f"entry has format version {version}, this code reads {FORMAT_VERSION}")
    raw = view[_PREFIX.size:_PREFIX.size + length]
    if raw.nbytes != length or zlib.crc32(raw) != header_crc:
        raise EntryRejected("corrupt", "entry header is truncated or fails its checksum")
    try:
        header = json.loads(bytes(raw))
        schema, found_key, data_bytes, specs, tree = (
            header[k] for k in ("schema", "key", "data_bytes", "arrays", "tree"))
    except (ValueError, KeyError, TypeError) as exc:
        raise EntryRejected("corrupt", f"entry header is malformed: {exc}") from exc
    if schema != schema_digest():
        raise EntryRejected("stale", f"entry has field schema {schema}, this code writes {schema_digest()}")
    if key is not None and found_key != key:
        raise EntryRejected("corrupt", f"entry is of mesh {found_key}, not {key}")
    start = _aligned(_PREFIX.size + length)
    if view.nbytes != start + data_bytes:
        raise EntryRejected("corrupt", f"entry is {view.nbytes:,} bytes, its header says {start + data_bytes:,}")
    arrays = _arrays(view[start:], specs)
    try:
        prepared = _decode_value(tree, arrays)
    except (TypeError, ValueError, KeyError, IndexError) as exc:
        raise EntryRejected("corrupt", f"entry does not rebuild a prepared mesh: {exc}") from exc
    if not isinstance(prepared, PreparedMesh) or prepared.mesh.content_hash != found_key:
        raise EntryRejected("corrupt", "entry does not hold the prepared mesh its header names")
    return prepared


def _raw(array: np.ndarray) -> memoryview:
    """The bytes of a C-contiguous array, without a copy (empty arrays included)."""
    return array.reshape(-1).view(np.uint8).data


def _aligned(n: int) -> int:
    return -(-n // ALIGN) * ALIGN


def block_checksums(views: list[memoryview]) -> list[list[int]]:
    """Per view, the crc32 of each ``BLOCK`` bytes of it (none for an empty view); on a
    thread per core when there is enough to check."""
    blocks = [(i, v[o:o + BLOCK]) for i, v in enumerate(views) for o in range(0, v.nbytes, BLOCK)]
    total = sum(v.nbytes for v in views)
    if total < _PARALLEL_BYTES:
        crcs = [zlib.crc32(block) for _, block in blocks]
    else:
        with ThreadPoolExecutor(min(len(blocks), os.cpu_count() or 1)) as pool:
            crcs = list(pool.map(lambda item: zlib.crc32(item[1]), blocks))
    out: list[list[int]] = [[] for _ in views]
    for (i, _), crc in zip(blocks, crcs, strict=True):
        out[i].append(crc)
    return out


def _arrays(view: memoryview, specs: list[dict[str, Any]]) -> list[np.ndarray]:
    """Each array of the entry, checked against its block checksums, as a read-only view."""
    placed: list[tuple[np.dtype[Any], tuple[int, ...], memoryview]] = []
    for i, spec in enumerate(specs):
        try:
            dtype = np.dtype(spec["dtype"])
            shape = tuple(int(n) for n in spec["shape"])
            offset, nbytes = int(spec["offset"]), int(spec["nbytes"])
        except (KeyError, TypeError, ValueError) as exc:
            raise EntryRejected("corrupt", f"array {i} is described badly: {exc}") from exc
        if dtype.hasobject or nbytes != dtype.itemsize * int(np.prod(shape)) or offset + nbytes > view.nbytes:
            raise EntryRejected("corrupt", f"array {i} ({spec['dtype']} {list(shape)}) does not fit the entry")
        placed.append((dtype, shape, view[offset:offset + nbytes]))
    for i, (spec, crcs) in enumerate(zip(specs, block_checksums([p[2] for p in placed]), strict=True)):
        if crcs != spec["crc32"]:
            raise EntryRejected("corrupt", f"array {i} ({spec['dtype']} {spec['shape']}) fails its checksum")
    arrays = []
    for dtype, shape, data in placed:
        array = np.frombuffer(data, dtype=dtype).reshape(shape)
        array.flags.writeable = False
        arrays.append(array)
    return arrays


def _encode_value(value: Any, arrays: list[np.ndarray]) -> Any:
    if value is None or isinstance(value, (bool, int, float, str)) and not isinstance(value, enum.Enum):
        return value
    if isinstance(value, np.ndarray):
        arrays.append(value)
        return {"$a": len(arrays) - 1}
    if isinstance(value, tuple):
        return [_encode_value(v, arrays) for v in value]
    name = type(value).__name__
    if _CLASSES.get(name) is not type(value):
        raise TypeError(f"a prepared mesh cannot hold a {type(value).__qualname__}: add its class to "
                        "renderer.prepared_io._CLASSES (and what it holds)")
    if isinstance(value, enum.Enum):
        return {"$e": name, "v": value.value}
    if isinstance(value, Texture):  # its lazily decoded source is written as pixels
        fields = {"name": value.name, "pixels": value.pixels, "sampler": value.sampler,
                  "uv_transform": value.uv_transform}
    else:
        fields = {name: getattr(value, name) for name, _ in _fields(type(value)) if not name.startswith("_")}
    return {"$d": name, "f": {k: _encode_value(v, arrays) for k, v in fields.items()}}


def _decode_value(tree: Any, arrays: list[np.ndarray]) -> Any:
    if tree is None or isinstance(tree, (bool, int, float, str)):
        return tree
    if isinstance(tree, list):
        return tuple(_decode_value(v, arrays) for v in tree)
    if "$a" in tree:
        return arrays[tree["$a"]]
    cls = _CLASSES[tree["$e"] if "$e" in tree else tree["$d"]]
    if "$e" in tree:
        return cls(tree["v"])
    fields = {k: _decode_value(v, arrays) for k, v in tree["f"].items()}
    if cls is Texture:
        return Texture.from_pixels(fields.pop("pixels"), fields.pop("name"), **fields)
    return cls(**fields)

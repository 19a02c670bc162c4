"""prepared_io: a prepared mesh written and read back is the same mesh, bit for bit, and
renders the same bytes; an entry that does not verify is rejected, never returned."""

from __future__ import annotations

import dataclasses
import enum
import json
import struct
import zlib
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from assetgen import masked_glb, obj_zip, two_material_glb, vertex_colored_ply

from api_schemas.request import RenderRequest
from renderer import prepared_io
from renderer.assets.textures import Sampler
from renderer.engine import Renderer
from renderer.mesh import load_mesh
from renderer.prepared import PreparedMesh
from renderer.prepared_io import EntryRejected, decode, encode

ASSETS = {"scene.glb": two_material_glb, "masked.glb": lambda: masked_glb()[0], "colors.ply": vertex_colored_ply,
          "model.zip": lambda: obj_zip()}


def built(data: bytes, name: str) -> PreparedMesh:
    return PreparedMesh.build(load_mesh(data, name))


def entry(prepared: PreparedMesh) -> bytes:
    return b"".join(encode(prepared))


def assert_identical(a: Any, b: Any, where: str = "prepared") -> None:
    """Every dataclass field (or listed ``FIELDS`` attribute) of ``a`` and ``b``, recursively (an oracle that walks the
    objects, not the codec): arrays equal in dtype, shape and bytes, the rest ==."""
    if isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray) and (a.dtype, a.shape) == (b.dtype, b.shape), where
        assert a.tobytes() == b.tobytes(), where
    elif dataclasses.is_dataclass(a) and not isinstance(a, type):
        assert type(a) is type(b), where
        for f in dataclasses.fields(a):
            if f.name in ("_smoothed",):  # a per-process cache, empty after a build
                continue
            if f.name == "_source":  # a texture's lazily decoded pixels
                assert_identical(a.pixels, b.pixels, f"{where}.pixels")
                continue
            assert_identical(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif hasattr(type(a), "FIELDS"):  # a slotted class that lists its attributes (MeshFeatures)
        assert type(a) is type(b), where
        for name in type(a).FIELDS:
            assert_identical(getattr(a, name), getattr(b, name), f"{where}.{name}")
    elif isinstance(a, tuple):
        assert isinstance(b, tuple) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_identical(x, y, f"{where}[{i}]")
    else:
        assert type(a) is type(b) and (a == b or (a != a and b != b)), f"{where}: {a!r} != {b!r}"


@pytest.mark.parametrize("name", ["stanford-bunny.obj", "spot.obj", "fandisk.obj"])
def test_a_shared_mesh_round_trips_bit_for_bit(meshes_dir: Path, name: str) -> None:
    prepared = built((meshes_dir / name).read_bytes(), name)
    loaded = decode(entry(prepared), key=prepared.mesh.content_hash)
    assert_identical(prepared, loaded)


@pytest.mark.parametrize("name", sorted(ASSETS))
def test_assets_round_trip_materials_textures_colors_and_parts(name: str) -> None:
    prepared = built(ASSETS[name](), name)
    loaded = decode(entry(prepared))
    assert_identical(prepared, loaded)
    assert loaded.mesh.materials == () or isinstance(loaded.mesh.materials[0].alpha_mode, enum.Enum)


def test_arrays_read_back_are_read_only_views_of_the_entry(meshes_dir: Path) -> None:
    prepared = built((meshes_dir / "teapot.obj").read_bytes(), "teapot.obj")
    buffer = bytearray(entry(prepared))
    loaded = decode(buffer)
    assert not loaded.mesh.vertices.flags.writeable and not loaded.features.corner_normals.flags.writeable
    assert np.shares_memory(loaded.mesh.faces, np.frombuffer(buffer, dtype=np.uint8))


@pytest.mark.parametrize("params", [
    {"preset": "toon"},
    {"preset": "technical", "output": {"format": "svg"}},
    {"lines": {"silhouette": {"method": "smooth"}}, "fill": {"smoothing": 2}},
], ids=["toon", "technical-svg", "smooth-smoothing"])
def test_a_loaded_entry_renders_the_same_bytes_as_a_built_one(renderer: Renderer, meshes_dir: Path,
                                                             params: dict[str, Any]) -> None:
    data = (meshes_dir / "spot.obj").read_bytes()
    request = RenderRequest.model_validate({**params, "output": {"width": 160, "height": 120,
                                                                 **params.get("output", {})}})
    prepared = built(data, "spot.obj")
    loaded = decode(entry(prepared))
    renders = []
    for mesh in (prepared, loaded):
        renderer.forget(mesh.mesh.content_hash)  # its own GPU buffers, from its own arrays
        renders.append(renderer.render(mesh, request).encode()[0])
        renderer.forget(mesh.mesh.content_hash)
    assert renders[0] == renders[1] and len(renders[0]) > 100


def corrupted(blob: bytes, at: int) -> bytes:
    return blob[:at] + bytes([blob[at] ^ 0x01]) + blob[at + 1:]


def rewritten_header(blob: bytes, edit: Any) -> bytes:
    """``blob`` with its header JSON edited and its header checksum made right again."""
    magic, version, length, _, zero = struct.unpack_from("<8sIIII", blob)
    header = json.loads(blob[24:24 + length])
    edit(header)
    raw = json.dumps(header, separators=(",", ":"), sort_keys=True).encode()
    assert len(raw) == length, "the edit must keep the header's length"
    return struct.pack("<8sIIII", magic, version, length, zlib.crc32(raw), zero) + raw + blob[24 + length:]


@pytest.fixture(scope="module")
def cube_entry() -> tuple[PreparedMesh, bytes]:
    from meshgen import cube_obj

    prepared = built(cube_obj(), "cube.obj")
    return prepared, entry(prepared)


def test_every_flipped_bit_of_an_array_is_caught(cube_entry: tuple[PreparedMesh, bytes]) -> None:
    _, blob = cube_entry
    length = struct.unpack_from("<I", blob, 12)[0]
    start = -(-(24 + length) // prepared_io.ALIGN) * prepared_io.ALIGN
    header = json.loads(blob[24:24 + length])
    for spec in header["arrays"]:
        if spec["nbytes"]:
            with pytest.raises(EntryRejected, match="fails its checksum") as caught:
                decode(corrupted(blob, start + spec["offset"] + spec["nbytes"] // 2))
            assert caught.value.reason == "corrupt"


@pytest.mark.parametrize("damage", ["header byte", "truncated", "extended", "magic", "empty"])
def test_a_damaged_entry_is_corrupt(cube_entry: tuple[PreparedMesh, bytes], damage: str) -> None:
    _, blob = cube_entry
    bad = {"header byte": corrupted(blob, 40), "truncated": blob[:-7], "extended": blob + b"\0" * 64,
           "magic": b"X" + blob[1:], "empty": b""}[damage]
    with pytest.raises(EntryRejected) as caught:
        decode(bad)
    assert caught.value.reason == "corrupt"


def test_another_meshs_entry_is_corrupt_for_this_key(cube_entry: tuple[PreparedMesh, bytes]) -> None:
    prepared, blob = cube_entry
    with pytest.raises(EntryRejected, match="is of mesh"):
        decode(blob, key="0" * 64)
    assert decode(blob, key=prepared.mesh.content_hash).mesh.content_hash == prepared.mesh.content_hash


def test_a_structure_the_classes_cannot_take_is_corrupt(cube_entry: tuple[PreparedMesh, bytes]) -> None:
    _, blob = cube_entry

    def rename(header: dict[str, Any]) -> None:  # a field this code does not have, same length
        fields = header["tree"]["f"]
        fields["radiuz"] = fields.pop("radius")

    with pytest.raises(EntryRejected, match="does not rebuild") as caught:
        decode(rewritten_header(blob, rename))
    assert caught.value.reason == "corrupt"


def test_another_format_version_is_stale(cube_entry: tuple[PreparedMesh, bytes]) -> None:
    _, blob = cube_entry
    older = blob[:8] + struct.pack("<I", prepared_io.FORMAT_VERSION + 1) + blob[12:]
    with pytest.raises(EntryRejected, match="format version") as caught:
        decode(older)
    assert caught.value.reason == "stale"


def test_another_field_schema_is_stale(cube_entry: tuple[PreparedMesh, bytes]) -> None:
    _, blob = cube_entry

    def other_schema(header: dict[str, Any]) -> None:
        header["schema"] = "f" * len(header["schema"])

    with pytest.raises(EntryRejected, match="field schema") as caught:
        decode(rewritten_header(blob, other_schema))
    assert caught.value.reason == "stale"


def test_adding_a_field_to_a_written_class_changes_the_schema(monkeypatch: pytest.MonkeyPatch,
                                                             cube_entry: tuple[PreparedMesh, bytes]) -> None:
    _, blob = cube_entry
    before = prepared_io.schema_digest()

    @dataclasses.dataclass(frozen=True)
    class Sampler2(Sampler):
        anisotropy: float = 1.0

    monkeypatch.setitem(prepared_io._CLASSES, "Sampler", Sampler2)
    assert prepared_io.schema_digest() != before
    with pytest.raises(EntryRejected) as caught:  # what was written before is stale now
        decode(blob)
    assert caught.value.reason == "stale"


def test_a_value_of_an_unknown_type_refuses_to_encode(cube_entry: tuple[PreparedMesh, bytes]) -> None:
    prepared, _ = cube_entry
    odd = dataclasses.replace(prepared, has_colors=[True])  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="cannot hold a list"):
        encode(odd)


def test_checksums_in_blocks_on_threads_catch_a_flip_in_any_block(meshes_dir: Path,
                                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(prepared_io, "BLOCK", 4096)
    monkeypatch.setattr(prepared_io, "_PARALLEL_BYTES", 0)  # the thread pool even for this small mesh
    prepared = built((meshes_dir / "teapot.obj").read_bytes(), "teapot.obj")
    blob = entry(prepared)
    assert_identical(prepared, decode(blob))
    length = struct.unpack_from("<I", blob, 12)[0]
    start = -(-(24 + length) // prepared_io.ALIGN) * prepared_io.ALIGN
    spec = max(json.loads(blob[24:24 + length])["arrays"], key=lambda s: s["nbytes"])
    assert len(spec["crc32"]) == -(-spec["nbytes"] // 4096) > 3
    with pytest.raises(EntryRejected, match="fails its checksum"):
        decode(corrupted(blob, start + spec["offset"] + spec["nbytes"] - 5))  # in its last block

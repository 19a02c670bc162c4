"""renderer.assets.archive through load_mesh: every hostile zip is refused with its class and a
message naming the limit or the entry; a good zip picks its model."""

from __future__ import annotations

import stat
import warnings
import zipfile

import pytest
from assetgen import obj_zip, two_material_glb, zip_files, zip_with
from meshgen import cube_obj

from renderer.assets.archive import ArchiveLimits, open_archive
from renderer.errors import LimitExceeded, MeshError
from renderer.mesh import content_hash, detect_format, load_mesh, supported_formats

CUBE = cube_obj()


def refused(data: bytes, error: type[Exception], message: str, **options: object) -> None:
    """``load_mesh`` raises exactly ``error`` with a message matching ``message``."""
    with pytest.raises(error, match=message) as caught:
        load_mesh(data, "upload.zip", **options)  # type: ignore[arg-type]
    assert type(caught.value) is error


def test_zip_is_a_supported_format() -> None:
    assert "zip" in supported_formats() and detect_format("Model.ZIP") == "zip"


def test_absolute_path_is_refused() -> None:
    refused(
        zip_with([(zipfile.ZipInfo("/etc/cube.obj"), CUBE)]),
        MeshError,
        r"^archive entry '/etc/cube.obj' has an absolute path; zip the model's folder",
    )


def test_windows_drive_path_is_refused() -> None:
    refused(zip_with([(zipfile.ZipInfo("C:/models/cube.obj"), CUBE)]), MeshError, "has an absolute path")


def test_dot_dot_path_is_refused() -> None:
    refused(
        zip_with([("cube.obj", CUBE), (zipfile.ZipInfo("../outside.png"), b"x")]),
        MeshError,
        r"^archive entry '../outside.png' climbs out of the archive with '..'",
    )


def test_symlink_entry_is_refused() -> None:
    link = zipfile.ZipInfo("textures/wood.png")
    link.external_attr = (stat.S_IFLNK | 0o777) << 16
    refused(
        zip_with([("cube.obj", CUBE), (link, b"/etc/passwd")]),
        MeshError,
        r"^archive entry 'textures/wood.png' is a symbolic link; links are not followed",
    )


def test_nested_zip_is_refused_by_name() -> None:
    refused(
        zip_with([("cube.obj", CUBE), ("more.zip", zip_files({"a.obj": CUBE}))]),
        MeshError,
        r"^archive entry 'more.zip' is itself an archive; nested archives are not unpacked",
    )


def test_nested_zip_is_refused_by_content() -> None:
    refused(
        zip_with([("cube.obj", CUBE), ("texture.png", zip_files({"a.obj": CUBE}))]),
        MeshError,
        "archive entry 'texture.png' is itself an archive",
    )


def test_two_models_without_model_are_refused_naming_both() -> None:
    data = zip_files({"a.obj": CUBE, "b.glb": two_material_glb()})
    refused(data, MeshError, r"^archive holds 2 model files \('a.obj', 'b.glb'\); say which one to load")
    assert load_mesh(data, "upload.zip", model="b.glb").parts == ("checker_quad", "red_box")
    assert load_mesh(data, "upload.zip", model="a.obj").faces.shape == (12, 3)


def test_a_model_not_in_the_archive_is_refused_listing_those_there() -> None:
    data = zip_files({"a.obj": CUBE, "b.obj": CUBE})
    refused(
        data,
        MeshError,
        r"^model 'c.obj' is not a model file in the archive; its model files: 'a.obj', 'b.obj'$",
        model="c.obj",
    )


def test_an_archive_without_a_model_is_refused() -> None:
    refused(zip_files({"notes.txt": b"hi"}), MeshError, r"^archive holds no model file; put one \(\.glb, \.gltf")


def test_too_many_entries_is_refused_naming_the_limit() -> None:
    entries = [("cube.obj", CUBE)] + [(f"t/{i}.png", b"") for i in range(1000)]
    refused(zip_with(entries), LimitExceeded, r"^archive has 1,001 entries; the limit is 1,000: zip only the model")


def test_too_many_bytes_is_refused_naming_the_limit() -> None:
    data = zip_files({"cube.obj": CUBE, "pad.bin": b"\0" * 20_000})
    assert len(data) < 5_000
    refused(
        data,
        LimitExceeded,
        rf"^archive expands to {20_000 + len(CUBE):,} bytes; the limit is 10,000 bytes$",
        max_bytes=10_000,
    )


def test_ratio_bomb_is_refused_naming_the_entry_and_the_limit() -> None:
    data = zip_files({"cube.obj": CUBE, "bomb.bin": b"\0" * 5_000_000})
    refused(
        data,
        LimitExceeded,
        r"^archive entry 'bomb.bin' expands [\d,]+x \(5,000,000 bytes from [\d,]+\); the limit is 200x$",
    )


def test_encrypted_entry_is_refused() -> None:
    data = bytearray(zip_files({"cube.obj": CUBE}))  # zipfile cannot encrypt: set the flag bit
    data[6] |= 0x1  # local file header, general purpose flags
    data[data.index(b"PK\x01\x02") + 8] |= 0x1  # central directory entry, same flags
    refused(bytes(data), MeshError, r"^archive entry 'cube.obj' is encrypted; upload an archive without a password")


def test_duplicate_names_are_refused() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # zipfile warns about the duplicate it is asked to write
        data = zip_with([("cube.obj", CUBE), ("cube.obj", CUBE)])
    refused(data, MeshError, r"^archive holds 'cube.obj' twice")


def test_not_a_zip_is_a_mesh_error() -> None:
    refused(b"not a zip at all", MeshError, r"^could not parse the file as zip archive: not a valid zip archive")


def test_macos_resource_forks_are_not_models() -> None:
    data = zip_files({"cube.obj": CUBE, "__MACOSX/._cube.obj": b"\0\5\26\7junk"})
    assert load_mesh(data, "upload.zip").faces.shape == (12, 3)


def test_zip_mesh_id_names_the_model_it_loaded() -> None:
    data = zip_files({"a.obj": CUBE, "b.obj": cube_obj(3.0)})
    a = load_mesh(data, "upload.zip", model="a.obj")
    assert a.content_hash == content_hash(data, "zip", model="a.obj")
    assert a.content_hash != load_mesh(data, "upload.zip", model="b.obj").content_hash
    single = obj_zip()
    assert load_mesh(single, "upload.zip").content_hash == content_hash(single, "zip")


def test_model_is_ignored_for_single_files() -> None:
    assert load_mesh(CUBE, "cube.obj", model="x.obj").content_hash == content_hash(CUBE, "obj")


def test_3mf_containers_share_the_archive_limits() -> None:
    bomb = zip_files({"3D/3dmodel.model": b"\0" * 5_000_000})
    with pytest.raises(LimitExceeded, match="entry '3D/3dmodel.model' expands"):
        open_archive(bomb, ArchiveLimits(), "3MF")
    with pytest.raises(LimitExceeded, match="archive has 3 entries; the limit is 2"):
        open_archive(zip_files({"a": b"", "b": b"", "c": b""}), ArchiveLimits(max_entries=2), "3MF")

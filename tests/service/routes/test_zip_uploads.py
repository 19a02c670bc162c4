"""Zip uploads over HTTP: a model with its files on every route that takes a mesh, `model`
choosing among several, and every hostile archive refused with its status and reason while
the service keeps serving."""

from __future__ import annotations

import json
import stat
import zipfile

import httpx
import pytest
from assetgen import obj_zip, two_material_glb, zip_files, zip_with
from liveserver import CUBE, SMALL, assert_problem, assert_still_serves


def upload(client: httpx.Client, data: bytes, name: str = "model.zip", **fields: str) -> httpx.Response:
    return client.post("/v1/meshes", files={"mesh": (name, data)}, data=fields)


def test_an_obj_mtl_png_zip_uploads_renders_by_id_and_renders_in_one_shot(client: httpx.Client) -> None:
    archive = obj_zip()
    info = upload(client, archive).json()
    assert info["format"] == "zip" and info["materials"]["count"] == 2 and len(info["parts"]) == 3
    by_id = client.post(f"/v1/meshes/{info['id']}/render", json=SMALL)
    one_shot = client.post("/v1/render", files={"mesh": ("model.zip", archive)}, data={"params": json.dumps(SMALL)})
    assert by_id.status_code == one_shot.status_code == 200 and by_id.content == one_shot.content


def test_model_picks_one_of_several_and_is_part_of_the_id(client: httpx.Client) -> None:
    archive = zip_files({"a/cube.obj": CUBE, "b/scene.glb": two_material_glb()})
    assert_problem(upload(client, archive), 400, "2 model files", "a/cube.obj", "b/scene.glb")
    cube = upload(client, archive, model="a/cube.obj").json()
    scene = upload(client, archive, model="b/scene.glb").json()
    assert (cube["faces"], cube["model"]) == (12, "a/cube.obj") and scene["materials"]["count"] == 2
    assert cube["id"] != scene["id"]
    rendered = client.post(f"/v1/meshes/{scene['id']}/render", json=SMALL)
    assert rendered.status_code == 200 and rendered.headers["content-type"] == "image/png"
    plain = upload(client, CUBE, "cube.obj").json()
    assert upload(client, CUBE, "cube.obj", model="anything").json()["id"] == plain["id"]  # one file: its own model


LINK = zipfile.ZipInfo("textures/wood.png")
LINK.external_attr = (stat.S_IFLNK | 0o777) << 16

HOSTILE = {
    "absolute path": (zip_with([(zipfile.ZipInfo("/etc/cube.obj"), CUBE)]), 400, "absolute path"),
    "dot-dot path": (zip_with([("cube.obj", CUBE), (zipfile.ZipInfo("../x.png"), b"x")]), 400, "'..'"),
    "symbolic link": (zip_with([("cube.obj", CUBE), (LINK, b"/etc/passwd")]), 400, "symbolic link"),
    "nested archive": (zip_with([("cube.obj", CUBE), ("more.zip", zip_files({"a.obj": CUBE}))]), 400, "nested archives"),
    "no model": (zip_files({"notes.txt": b"hi"}), 400, "no model file"),
    "too many entries": (zip_with([("cube.obj", CUBE)] + [(f"t/{i}.png", b"") for i in range(1000)]), 413,
                         "1,001 entries"),
    "ratio bomb": (zip_files({"cube.obj": CUBE, "bomb.bin": b"\0" * 3_000_000}), 413, "the limit is 200x"),
    "over the upload limit": (zip_files({"cube.obj": CUBE, "pad.bin": b"\0" * 5_000_000}), 413, "the limit is"),
    "not a zip": (b"PK\3\4 but no archive", 400, "zip"),
}


@pytest.mark.parametrize("case", sorted(HOSTILE))
def test_hostile_archives_are_refused_with_the_reason_on_both_routes(client: httpx.Client, case: str) -> None:
    data, status, needle = HOSTILE[case]
    assert_problem(upload(client, data), status, needle)
    one_shot = client.post("/v1/render", files={"mesh": ("model.zip", data)}, data={"params": json.dumps(SMALL)})
    assert_problem(one_shot, status, needle)
    assert_still_serves(client)


def test_a_texture_missing_from_the_zip_is_a_warning_not_an_error(client: httpx.Client) -> None:
    archive = obj_zip(texture=False)
    info = upload(client, archive).json()
    assert any("checker.png" in w for w in info["warnings"]), info["warnings"]
    assert client.post(f"/v1/meshes/{info['id']}/render", json=SMALL).status_code == 200

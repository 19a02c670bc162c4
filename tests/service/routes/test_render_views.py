"""Multi-view requests over HTTP: sheets, animations, sprites (the header), bad combinations."""

from __future__ import annotations

import io
import json

import httpx
import numpy as np
from liveserver import CUBE, LiveServer, assert_problem, assert_still_serves
from PIL import Image

TILE = {"width": 40, "height": 30, "antialias": 1}


def post(client: httpx.Client, params: object, **kwargs: object) -> httpx.Response:
    return client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)},  # type: ignore[arg-type]
                       data={"params": json.dumps(params)}, **kwargs)


def test_a_sprite_comes_with_its_frame_rectangles_in_a_header(client: httpx.Client) -> None:
    r = post(client, {"turntable": {"frames": 12, "elevation": 30.0}, "output": {**TILE, "layout": "sprite"}})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "image/png"
    sidecar = json.loads(r.headers["x-inkmesh-sprite"])
    assert [f["camera"]["azimuth"] for f in sidecar["frames"]] == [30.0 * i for i in range(12)]
    assert Image.open(io.BytesIO(r.content)).size == (sidecar["width"], sidecar["height"]) == (480, 30)


def test_a_stored_mesh_renders_a_webp_turntable_and_a_sheet(client: httpx.Client) -> None:
    mesh_id = client.post("/v1/meshes", files={"mesh": ("cube.obj", CUBE)}).json()["id"]
    r = client.post(f"/v1/meshes/{mesh_id}/render", json={
        "turntable": {"frames": 5}, "output": {**TILE, "layout": "animation", "format": "webp"}})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "image/webp" and "x-inkmesh-sprite" not in r.headers
    assert Image.open(io.BytesIO(r.content)).n_frames == 5
    views = [{"azimuth": 10.0}, {"azimuth": 100.0}]
    sheet = client.post(f"/v1/meshes/{mesh_id}/render", json={"views": views, "output": {**TILE, "layout": "sheet"}})
    one = client.post(f"/v1/meshes/{mesh_id}/render", json={"camera": views[1], "output": TILE})
    tiles = np.asarray(Image.open(io.BytesIO(sheet.content)))
    np.testing.assert_array_equal(tiles[:, 40:], np.asarray(Image.open(io.BytesIO(one.content))))


def test_bad_view_combinations_are_422_naming_the_fields(client: httpx.Client) -> None:
    for params, words in (
        ({"views": [{}], "turntable": {}, "output": {"layout": "sheet"}}, "views and turntable each give the views"),
        ({"turntable": {"frames": 2}, "output": {"layout": "single"}}, "output.layout"),
        ({"turntable": {}, "output": {"layout": "animation"}}, "'webp' or 'apng'"),
    ):
        assert_problem(post(client, params), 422, words)
    assert_still_serves(client)


def test_a_turntable_parses_its_mesh_once(client: httpx.Client, server: LiveServer) -> None:
    parses = server.metric("inkmesh_mesh_parses_total")
    mesh = CUBE + b"\n# a turntable of its own\n"
    r = client.post("/v1/render", files={"mesh": ("cube.obj", mesh)},
                    data={"params": json.dumps({"turntable": {"frames": 12}, "output": {**TILE, "layout": "sprite"}})})
    assert r.status_code == 200, r.text
    assert server.metric("inkmesh_mesh_parses_total") == parses + 1, "one parse for 12 views"

"""Hostile params on every route, as a multipart ``params`` part or as a JSON body: nesting
thousands deep, integers thousands of digits long, bytes that are not UTF-8, lone surrogate
escapes. Each is a 4xx problem+json naming what is wrong, and the service keeps serving."""

from __future__ import annotations

import httpx
import pytest
from liveserver import CUBE, LiveServer, assert_problem, assert_still_serves

from service.app import create_app
from service.settings import Settings

# name -> (document, what the detail names: as a JSON body, as a multipart part; a form
# part's bytes are decoded with replacement characters before inkmesh sees them)
HOSTILE = {
    "deep-arrays": (b"[" * 50_000 + b"]" * 50_000, "levels deep", "levels deep"),
    "deep-objects": (b'{"output":' * 20_000 + b"{}" + b"}" * 20_000, "levels deep", "levels deep"),
    "huge-integer": (b'{"output": {"width": ' + b"7" * 20_000 + b"}}", "characters long", "characters long"),
    "huge-exponent": (b'{"camera": {"distance": 1e' + b"9" * 500 + b"}}", "characters long", "characters long"),
    "not-utf8": (b'{"output": {"background": "\xff\xfe"}}', "UTF-8", "params.output.background"),
}


@pytest.fixture(scope="module")
def mesh_id(server: LiveServer) -> str:
    with server.client() as client:
        return str(client.post("/v1/meshes", files={"mesh": ("cube.obj", CUBE)}).json()["id"])


@pytest.mark.parametrize("name", list(HOSTILE))
def test_hostile_params_in_the_multipart_part_are_422(client: httpx.Client, name: str) -> None:
    text, _, needle = HOSTILE[name]
    r = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE), "params": (None, text)})
    body = assert_problem(r, 422, needle)
    assert body["errors"][0]["loc"][0] == "params"  # type: ignore[index]
    assert_still_serves(client)


@pytest.mark.parametrize("name", list(HOSTILE))
def test_a_hostile_json_body_is_422(client: httpx.Client, mesh_id: str, name: str) -> None:
    text, needle, _ = HOSTILE[name]
    r = client.post(f"/v1/meshes/{mesh_id}/render", content=text, headers={"Content-Type": "application/json"})
    body = assert_problem(r, 422, needle)
    assert body["errors"][0]["loc"] == ["body"]  # type: ignore[index]
    assert_still_serves(client)


def test_a_key_with_a_lone_surrogate_is_422_in_ascii_json(client: httpx.Client, mesh_id: str) -> None:
    r = client.post(f"/v1/meshes/{mesh_id}/render", content=b'{"\\ud800": 1, "output": {"width": 64, "height": 48}}',
                    headers={"Content-Type": "application/json"})
    body = assert_problem(r, 422, "string")
    assert body["errors"][0]["loc"][0] == "body"  # type: ignore[index]
    r = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE), "params": (None, b'{"\\udfff": {}}')})
    assert_problem(r, 422, "params")
    assert_still_serves(client)


def test_an_infinite_camera_distance_is_a_4xx(client: httpx.Client) -> None:
    r = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)},
                    data={"params": '{"camera": {"distance": 1e400}, "output": {"width": 64, "height": 48}}'})
    assert 400 <= r.status_code < 500, r.text
    assert_still_serves(client)


def _routes() -> list[tuple[str, str]]:
    app = create_app(Settings(workers=1))
    found = []
    for path, item in app.openapi()["paths"].items():
        for method in item:
            found.append((method.upper(), path))
    return found


@pytest.mark.parametrize(("method", "path"), _routes())
@pytest.mark.parametrize("name", ["deep-arrays", "huge-integer", "not-utf8"])
def test_every_route_answers_a_hostile_json_body_below_500(client: httpx.Client, mesh_id: str, method: str,
                                                           path: str, name: str) -> None:
    url = path.replace("{mesh_id}", mesh_id).replace("{name}", "technical")
    r = client.request(method, url, content=HOSTILE[name][0], headers={"Content-Type": "application/json"})
    assert r.status_code < 500, (method, path, r.status_code, r.text[:300])
    if r.status_code >= 400:
        assert r.headers["content-type"].startswith("application/problem+json")
    if method == "DELETE" and r.status_code == 204:  # the cube is gone: put it back
        client.post("/v1/meshes", files={"mesh": ("cube.obj", CUBE)})
    assert_still_serves(client)


"""API keys over a live server: 401s with WWW-Authenticate, both ways of presenting a key,
open probes, /metrics open unless INKMESH_METRICS_AUTH, each key its own mesh space."""

from __future__ import annotations

import asyncio
from pathlib import Path

import httpx
import pytest
from keyed import KEYS, keyed, keys_file
from liveserver import CUBE, SMALL, LiveServer, assert_problem, assert_still_serves, start_server, stop_server

from service.app import create_app
from service.settings import Settings


@pytest.mark.parametrize(("headers", "needle", "challenge"), [
    ({}, "needs an API key", 'Bearer realm="inkmesh"'),
    ({"Authorization": "Bearer wrong-key"}, "not valid", 'Bearer realm="inkmesh", error="invalid_token"'),
    ({"X-API-Key": "wrong-key"}, "not valid", 'Bearer realm="inkmesh", error="invalid_token"'),
    ({"Authorization": "Basic YWxpY2U6eA=="}, "needs an API key", 'Bearer realm="inkmesh"'),
])
def test_a_v1_route_without_a_valid_key_is_401_with_a_bearer_challenge(
        keyed_server: LiveServer, headers: dict[str, str], needle: str, challenge: str) -> None:
    before = keyed_server.metric("inkmesh_auth_failures_total")
    with httpx.Client(base_url=keyed_server.url, headers=headers, timeout=60) as client:
        for method, path in (("GET", "/v1/presets"), ("POST", "/v1/render"), ("GET", "/v1/meshes/" + "0" * 64),
                             ("GET", "/v1/nowhere")):
            r = client.request(method, path)
            body = assert_problem(r, 401, needle)
            assert r.headers["www-authenticate"] == challenge
            assert body["type"] == "urn:inkmesh:problem:unauthorized" and r.headers["x-request-id"]
    assert keyed_server.metric("inkmesh_auth_failures_total") == before + 4
    with keyed(keyed_server, "alice") as client:
        assert_still_serves(client)


@pytest.mark.parametrize("header", ["bearer", "x-api-key"])
def test_either_header_carries_the_key(keyed_server: LiveServer, header: str) -> None:
    with keyed(keyed_server, "alice", header=header) as client:
        assert client.get("/v1/presets").status_code == 200
        assert_still_serves(client)


def test_probes_and_metrics_stay_open(keyed_server: LiveServer) -> None:
    for path in ("/healthz", "/readyz", "/metrics"):
        assert httpx.get(keyed_server.url + path, timeout=30).status_code == 200, path


def test_metrics_need_a_key_with_metrics_auth(keyed_server: LiveServer) -> None:
    settings = Settings(**{**keyed_server.settings.model_dump(), "metrics_auth": True})
    live = start_server(settings)
    try:
        assert_problem(httpx.get(live.url + "/metrics", timeout=30), 401, "API key")
        with keyed(live, "bob") as client:
            assert client.get("/metrics").status_code == 200
        assert httpx.get(live.url + "/healthz", timeout=30).status_code == 200
    finally:
        stop_server(live)


def test_another_keys_mesh_is_404_on_get_render_and_delete(keyed_server: LiveServer) -> None:
    mesh = CUBE + b"# alice's own\n"
    with keyed(keyed_server, "alice") as alice, keyed(keyed_server, "bob") as bob:
        mesh_id = alice.post("/v1/meshes", files={"mesh": ("cube.obj", mesh)}).json()["id"]
        assert alice.get(f"/v1/meshes/{mesh_id}").status_code == 200
        unknown = bob.get("/v1/meshes/" + "f" * 64)
        for r in (bob.get(f"/v1/meshes/{mesh_id}"), bob.post(f"/v1/meshes/{mesh_id}/render", json=SMALL),
                  bob.delete(f"/v1/meshes/{mesh_id}")):
            body = assert_problem(r, 404, "no mesh with id")
            assert body["title"] == unknown.json()["title"]  # the same answer as an id nobody has
        assert alice.post(f"/v1/meshes/{mesh_id}/render", json=SMALL).status_code == 200
        assert_still_serves(bob)


def test_another_keys_async_job_is_404_on_status_result_and_cancel(keyed_server: LiveServer) -> None:
    import json
    import time

    spin = {"turntable": {"frames": 2}, "output": {"width": 32, "height": 32, "layout": "sprite"}}
    with keyed(keyed_server, "alice") as alice, keyed(keyed_server, "bob") as bob:
        r = alice.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(spin)},
                       headers={"Prefer": "respond-async"})
        assert r.status_code == 202, r.text
        location = r.headers["location"]
        end = time.monotonic() + 60
        while (status := alice.get(location).json())["state"] not in ("done", "failed") and time.monotonic() < end:
            time.sleep(0.05)
        assert status["state"] == "done", status
        for other in (bob.get(location), bob.get(status["result"]), bob.delete(location)):
            assert_problem(other, 404, "no job with id")
        assert alice.get(status["result"]).status_code == 200  # still alice's, not cancelled by bob
        assert alice.get(location).json()["state"] == "done"


def test_the_same_bytes_uploaded_by_two_keys_are_two_entries(keyed_server: LiveServer) -> None:
    mesh = CUBE + b"# shared bytes\n"
    with keyed(keyed_server, "alice") as alice, keyed(keyed_server, "bob") as bob:
        first = alice.post("/v1/meshes", files={"mesh": ("cube.obj", mesh)})
        second = bob.post("/v1/meshes", files={"mesh": ("cube.obj", mesh)})
        assert first.status_code == second.status_code == 201  # new in each space
        assert first.json()["id"] == second.json()["id"]
        assert bob.delete(f"/v1/meshes/{first.json()['id']}").status_code == 204
        assert alice.get(f"/v1/meshes/{first.json()['id']}").status_code == 200


def test_a_key_past_its_store_cap_loses_its_own_oldest_mesh_only(keyed_server: LiveServer) -> None:
    with keyed(keyed_server, "alice") as alice, keyed(keyed_server, "bob") as bob:
        bobs = bob.post("/v1/meshes", files={"mesh": ("cube.obj", CUBE + b"# bob keeps\n")}).json()["id"]
        ids = [alice.post("/v1/meshes", files={"mesh": ("cube.obj", CUBE + f"# cap {n}\n".encode())}).json()["id"]
               for n in range(4)]
        assert alice.get(f"/v1/meshes/{ids[0]}").status_code == 404  # evicted: over 2 kB in alice's space
        assert alice.get(f"/v1/meshes/{ids[-1]}").status_code == 200
        assert bob.get(f"/v1/meshes/{bobs}").status_code == 200
        big = alice.post("/v1/meshes", files={"mesh": ("big.obj", CUBE + b"#" + b"x" * 4_000 + b"\n")})
        assert_problem(big, 413, "INKMESH_STORE_KEY_MAX_BYTES")
        assert_still_serves(alice)


def test_a_browser_preflight_needs_no_key_and_a_401_is_readable_cross_origin(tmp_path: Path) -> None:
    """CORS sits outside the key check: the preflight passes, the 401 carries the CORS headers."""
    settings = Settings(workers=1, store_dir=tmp_path, cors_origins=["https://app.example"],
                        api_keys_file=keys_file(tmp_path))
    origin = {"Origin": "https://app.example"}
    preflight = call(settings, "OPTIONS", "/v1/presets", {**origin, "Access-Control-Request-Method": "GET",
                                                          "Access-Control-Request-Headers": "authorization"})
    assert preflight.status_code == 200
    assert "authorization" in preflight.headers["access-control-allow-headers"].lower()
    refused = call(settings, "GET", "/v1/presets", origin)
    assert refused.status_code == 401 and refused.headers["access-control-allow-origin"] == "https://app.example"
    allowed = call(settings, "GET", "/v1/presets", {**origin, "Authorization": f"Bearer {KEYS['alice']}"})
    assert allowed.status_code == 200


def call(settings: Settings, method: str, path: str, headers: dict[str, str]) -> httpx.Response:
    async def go() -> httpx.Response:
        transport = httpx.ASGITransport(app=create_app(settings))
        async with httpx.AsyncClient(transport=transport, base_url="http://inkmesh") as client:
            return await client.request(method, path, headers=headers)

    return asyncio.run(go())

"""/healthz, /readyz, /metrics and the OpenAPI document."""

from __future__ import annotations

import httpx
from liveserver import LiveServer

from api_schemas.presets import PRESETS


def test_healthz_is_ok(client: httpx.Client) -> None:
    r = client.get("/healthz")
    assert r.status_code == 200 and r.json() == {"status": "ok"}


def test_readyz_names_the_gl_renderer_and_every_worker(client: httpx.Client, server: LiveServer) -> None:
    body = client.get("/readyz").json()
    assert body["status"] == "ready" and body["renderer"]
    assert len(body["workers"]) == server.settings.workers
    assert all(w["renderer"] == body["renderer"] for w in body["workers"])


def test_metrics_export_every_family(client: httpx.Client) -> None:
    client.get("/healthz")
    text = client.get("/metrics").text
    for name in ("inkmesh_http_requests_total", "inkmesh_render_seconds_bucket", "inkmesh_queue_depth",
                 "inkmesh_workers_busy", "inkmesh_worker_restarts", "inkmesh_mesh_store_bytes",
                 "inkmesh_mesh_parses_total", "inkmesh_queue_wait_seconds_bucket"):
        assert name in text, name
    assert 'inkmesh_http_requests_total{method="GET",route="/healthz",status="200"}' in text


def test_openapi_documents_every_error_as_problem_json(client: httpx.Client) -> None:
    spec = client.get("/openapi.json").json()
    schemas = spec["components"]["schemas"]
    assert {"Problem", "ValidationProblem", "RenderRequest", "MeshInfo"} <= set(schemas)
    ops = [(path, method, op) for path, item in spec["paths"].items() for method, op in item.items()]
    assert {p for p, _, _ in ops} >= {"/v1/render", "/v1/meshes", "/v1/meshes/{mesh_id}",
                                      "/v1/meshes/{mesh_id}/render", "/v1/presets",
                                      "/v1/presets/{name}", "/healthz", "/readyz", "/metrics"}
    for path, method, op in ops:
        for code, response in op["responses"].items():
            if code.startswith(("4", "5")) and path not in ("/readyz",):
                assert "application/problem+json" in response["content"], (path, method, code)
    render = spec["paths"]["/v1/render"]["post"]
    assert {"400", "413", "415", "422", "500", "503", "504"} <= set(render["responses"])
    assert set(render["responses"]["200"]["content"]) == {"image/png", "image/svg+xml", "image/webp", "image/apng"}
    assert render["responses"]["202"]["content"]["application/json"]["schema"]["$ref"].endswith("/JobStatus")
    assert "Retry-After" in render["responses"]["503"]["headers"]


def test_openapi_has_an_example_for_each_preset(client: httpx.Client) -> None:
    spec = client.get("/openapi.json").json()
    body = spec["paths"]["/v1/meshes/{mesh_id}/render"]["post"]["requestBody"]["content"]["application/json"]
    assert set(PRESETS) <= set(body["examples"])
    assert body["schema"]["anyOf"][0]["$ref"].endswith("/RenderRequest")
    preset = spec["paths"]["/v1/presets/{name}"]["get"]["responses"]["200"]["content"]["application/json"]
    assert set(preset["examples"]) == set(PRESETS)
    multipart = spec["paths"]["/v1/render"]["post"]["requestBody"]["content"]["multipart/form-data"]
    assert multipart["encoding"]["params"]["contentType"] == "application/json"


def test_interactive_docs_are_served(client: httpx.Client) -> None:
    r = client.get("/docs")
    assert r.status_code == 200 and "swagger" in r.text.lower()

"""openapi.json and the generated clients are what the service generates now."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_committed_openapi_json_is_what_the_app_generates() -> None:
    r = subprocess.run([sys.executable, "scripts/export_openapi.py", "--check"], cwd=REPO,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_generated_clients_are_committed_as_generated() -> None:
    """Both clients regenerated from the app's document equal the committed trees."""
    r = subprocess.run(["bash", "scripts/gen_clients.sh", "--check"], cwd=REPO,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr


def test_operation_ids_are_the_route_names() -> None:
    spec = json.loads((REPO / "openapi.json").read_text(encoding="utf-8"))
    ids = {(method, path): op["operationId"] for path, item in spec["paths"].items() for method, op in item.items()}
    assert ids == {
        ("post", "/v1/render"): "render", ("post", "/v1/meshes"): "upload_mesh",
        ("get", "/v1/meshes/{mesh_id}"): "get_mesh", ("delete", "/v1/meshes/{mesh_id}"): "delete_mesh",
        ("post", "/v1/meshes/{mesh_id}/render"): "render_mesh", ("get", "/v1/presets"): "list_presets",
        ("get", "/v1/presets/{name}"): "get_preset", ("get", "/healthz"): "healthz",
        ("get", "/readyz"): "readyz", ("get", "/metrics"): "metrics",
        ("get", "/v1/jobs/{job_id}"): "get_job", ("delete", "/v1/jobs/{job_id}"): "cancel_job",
        ("get", "/v1/jobs/{job_id}/result"): "get_job_result",
    }


def test_responses_declare_media_types_and_problem_schemas() -> None:
    spec = json.loads((REPO / "openapi.json").read_text(encoding="utf-8"))
    for path in ("/v1/render", "/v1/meshes/{mesh_id}/render"):
        op = spec["paths"][path]["post"]
        binary = {"schema": {"type": "string", "format": "binary"}}
        assert op["responses"]["200"]["content"] == {"image/png": binary, "image/svg+xml": binary,
                                                     "image/webp": binary, "image/apng": binary}
        assert op["responses"]["503"]["headers"]["Retry-After"]["required"] is True
        problems = {code: r["content"]["application/problem+json"]["schema"]["$ref"].rsplit("/", 1)[-1]
                    for code, r in op["responses"].items() if code[0] in "45"}
        assert problems["422"] == "ValidationProblem" and problems["503"] == "UnavailableProblem"
        assert set(problems.values()) <= {"Problem", "ValidationProblem", "UnsupportedFormatProblem",
                                          "UnavailableProblem", "RateLimitedProblem"}
        assert problems["429"] == "RateLimitedProblem" and problems["401"] == "Problem"
    form = spec["components"]["schemas"]["RenderForm"]["properties"]
    assert form["params"]["allOf"] == [{"$ref": "#/components/schemas/RenderRequest"}]
    assert form["format"]["type"] == "string"  # a multipart part is never null


def test_union_tags_are_required_except_on_the_default_variant() -> None:
    schemas = json.loads((REPO / "openapi.json").read_text(encoding="utf-8"))["components"]["schemas"]
    assert "method" not in schemas["ObjectSpace"].get("required", [])
    assert "mode" not in schemas["ToonFill"].get("required", [])
    for name in ("TextureSilhouette", "BackfaceLines", "BackfaceFill", "ImageSpace"):
        assert "method" in schemas[name]["required"], name
    for name in ("NoFill", "FlatFill", "LambertFill", "GoochFill"):
        assert "mode" in schemas[name]["required"], name

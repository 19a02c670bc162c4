"""deploy/: the Kubernetes manifests against the real schemas (kubernetes-validate, strict:
unknown fields fail), the compose file against the compose-spec schema (check-jsonschema),
and the numbers that must agree across files (ports, user, grace periods, settings)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import kubernetes_validate
import pytest
import yaml

from service.settings import Settings

REPO = Path(__file__).resolve().parents[2]
K8S = REPO / "deploy" / "k8s"
COMPOSE = REPO / "deploy" / "compose.yaml"
VERSIONS = ["1.29.0", kubernetes_validate.utils.latest_version()]  # oldest supported, newest
MANIFESTS = sorted(p for p in K8S.glob("*.yaml") if p.name != "kustomization.yaml")


def docs(path: Path) -> list[dict[str, Any]]:
    return [d for d in yaml.safe_load_all(path.read_text()) if d]


def resource(kind: str, name: str) -> dict[str, Any]:
    for path in MANIFESTS:
        for doc in docs(path):
            if doc["kind"] == kind and doc["metadata"]["name"] == name:
                return doc
    raise AssertionError(f"no {kind}/{name} in deploy/k8s")


def settings_from(env: dict[str, str], monkeypatch: pytest.MonkeyPatch) -> Settings:
    """``env`` read as the service would read it (every key must be a known setting)."""
    for key in list(os.environ):
        if key.startswith("INKMESH_"):
            monkeypatch.delenv(key)
    for key, value in env.items():
        assert key.startswith("INKMESH_"), key
        monkeypatch.setenv(key, str(value))
    return Settings()


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("path", MANIFESTS, ids=lambda p: p.name)
def test_manifest_validates_strictly(path: Path, version: str) -> None:
    for doc in docs(path):
        try:
            kubernetes_validate.validate(doc, version, strict=True)
        except kubernetes_validate.ValidationError as exc:
            where = ".".join(str(p) for p in exc.path)
            raise AssertionError(f"{path.name} {doc['kind']}: {where}: {exc.message}") from None


def test_kustomization_lists_every_manifest() -> None:
    kustomization = yaml.safe_load((K8S / "kustomization.yaml").read_text())
    assert sorted(kustomization["resources"]) == [p.name for p in MANIFESTS]


def test_the_configmap_holds_valid_settings(monkeypatch: pytest.MonkeyPatch) -> None:
    settings = settings_from(resource("ConfigMap", "inkmesh")["data"], monkeypatch)
    host = re.match(r"redis://([^:/]+)", settings.mesh_store)
    assert host, settings.mesh_store
    resource("Service", host.group(1))  # the Redis Service the URL names exists


def test_the_deployment_probes_sizes_and_grace(monkeypatch: pytest.MonkeyPatch) -> None:
    settings = settings_from(resource("ConfigMap", "inkmesh")["data"], monkeypatch)
    pod = resource("Deployment", "inkmesh")["spec"]["template"]["spec"]
    (c,) = pod["containers"]
    assert c["readinessProbe"]["httpGet"]["path"] == "/readyz"
    assert c["livenessProbe"]["httpGet"]["path"] == "/healthz"
    assert c["ports"][0]["containerPort"] == 8000
    assert {"cpu", "memory"} <= c["resources"]["requests"].keys()
    assert "memory" in c["resources"]["limits"]
    limit_mib = int(c["resources"]["limits"]["memory"].removesuffix("Mi"))
    assert limit_mib >= settings.workers * settings.worker_memory_mb  # RLIMIT_DATA fires first
    pre_stop = int(c["lifecycle"]["preStop"]["exec"]["command"][1])
    assert pod["terminationGracePeriodSeconds"] >= pre_stop + settings.shutdown_grace_s + 5
    assert pod["terminationGracePeriodSeconds"] <= pre_stop + settings.shutdown_grace_s + 15
    dockerfile = (REPO / "Dockerfile").read_text()
    assert f"USER {pod['securityContext']['runAsUser']}:" in dockerfile
    assert "EXPOSE 8000" in dockerfile


def test_service_and_hpa_point_at_the_deployment() -> None:
    deployment = resource("Deployment", "inkmesh")
    labels = deployment["spec"]["template"]["metadata"]["labels"]
    service = resource("Service", "inkmesh")
    assert service["spec"]["selector"].items() <= labels.items()
    assert service["spec"]["ports"][0]["targetPort"] == "http"
    target = resource("HorizontalPodAutoscaler", "inkmesh")["spec"]["scaleTargetRef"]
    assert (target["kind"], target["name"]) == ("Deployment", "inkmesh")
    redis = resource("Deployment", "inkmesh-redis")["spec"]["template"]["spec"]["containers"][0]
    args = redis["args"]
    assert args[args.index("--maxmemory-policy") + 1] == "allkeys-lru"


def test_compose_file_validates_against_the_compose_spec() -> None:
    checker = Path(sys.executable).parent / "check-jsonschema"
    done = subprocess.run([str(checker), "--builtin-schema", "vendor.compose-spec", str(COMPOSE)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr


def test_compose_runs_two_replicas_on_one_redis_behind_nginx(monkeypatch: pytest.MonkeyPatch) -> None:
    services = yaml.safe_load(COMPOSE.read_text())["services"]
    assert set(services) == {"inkmesh", "redis", "nginx"}
    ink = services["inkmesh"]
    assert ink["deploy"]["replicas"] == 2
    assert ink["build"]["dockerfile"] == "Dockerfile" and (COMPOSE.parent / ink["build"]["context"]).resolve() == REPO
    settings = settings_from(ink["environment"], monkeypatch)
    assert settings.mesh_store.startswith("redis://redis:")
    assert int(ink["stop_grace_period"].removesuffix("s")) > settings.shutdown_grace_s
    redis_cmd = services["redis"]["command"]
    assert redis_cmd[redis_cmd.index("--maxmemory-policy") + 1] == "allkeys-lru"
    mount = services["nginx"]["volumes"][0].split(":")
    nginx = (COMPOSE.parent / mount[0]).read_text()
    assert "server inkmesh:8000" in nginx
    body = re.search(r"client_max_body_size (\d+)m;", nginx)
    assert body and int(body.group(1)) * 2**20 == settings.max_upload_bytes
    read = re.search(r"proxy_read_timeout (\d+)s;", nginx)
    assert read and int(read.group(1)) > settings.render_timeout_s

"""The generated TypeScript client (clients/typescript, npm package inkmesh-client): strict
``tsc`` of the library, then its Node 20 ``node --test`` suite against a live server."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

from liveserver import LiveServer

REPO = Path(__file__).resolve().parents[2]
TS = REPO / "clients" / "typescript"


def _run(*cmd: str, env: dict[str, str] | None = None, timeout: float = 300) -> str:
    r = subprocess.run(cmd, cwd=TS, env=env, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stdout[-6000:]}\n{r.stderr[-6000:]}"
    return r.stdout


def _install() -> None:
    """Node 20+ (apt-get when missing) and the locked devDependencies (npm ci when stale)."""
    subprocess.run(["bash", str(REPO / "scripts" / "setup_node.sh")], check=True, timeout=600)
    stamp = TS / "node_modules" / ".package-lock.json"
    if not stamp.exists() or stamp.stat().st_mtime < (TS / "package-lock.json").stat().st_mtime:
        _run("npm", "ci", "--no-audit", "--no-fund", "--ignore-scripts", "--loglevel=error", timeout=600)


def test_package_is_esm_without_runtime_dependencies() -> None:
    package = json.loads((TS / "package.json").read_text(encoding="utf-8"))
    assert package["name"] == "inkmesh-client" and package["type"] == "module"
    assert not package.get("dependencies")
    assert package["devDependencies"]["@hey-api/openapi-ts"] == "0.95.0"
    assert package["devDependencies"]["typescript"].startswith("5.")


def test_typescript_client_suite_passes_against_a_live_server(contract_server: LiveServer, meshes_dir: Path) -> None:
    _install()
    _run("npm", "run", "--silent", "build")  # strict tsc of src/ alone, DOM types, no Node types
    env = {**os.environ, "INKMESH_TEST_URL": contract_server.url, "INKMESH_TEST_MESHES": str(meshes_dir)}
    out = _run("npm", "test", "--silent", env=env)
    assert "# fail 0" in out, out

"""The web page's API key field in a real browser, against a service with API keys: 401s
shown without a key; with one, the page works and the key is sent only as a header (never
in a URL, storage or the copied curl commands)."""

from __future__ import annotations

import json
import subprocess
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
import uvicorn
from readiness import wait_ready
from webtools import WEB, free_socket

from service.app import create_app
from service.keys import hash_key
from service.settings import Settings

KEY = "page-key-5f0c1b2a9d"


@pytest.fixture(scope="module")
def keyed_url(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    directory = tmp_path_factory.mktemp("web-keys")
    keys = directory / "keys.json"
    keys.write_text(json.dumps({"page": {"sha256": hash_key(KEY)}}), encoding="utf-8")
    settings = Settings(workers=1, store_dir=directory / "store", web_dir=WEB / "dist", api_keys_file=keys,
                        log_level="warning", shutdown_grace_s=5.0)
    sock = free_socket()
    url = f"http://127.0.0.1:{sock.getsockname()[1]}"
    server = uvicorn.Server(uvicorn.Config(create_app(settings), log_level="warning", ws="none", lifespan="on"))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    wait_ready(url, timeout_s=120, alive=lambda: None if thread.is_alive() else "its thread ended")
    yield url
    server.should_exit = True
    thread.join(60)


@pytest.fixture(scope="module")
def seen(keyed_url: str, meshes_dir: Path, node: str, chromium: Path,
         tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    out = tmp_path_factory.mktemp("web-keys-ui")
    subprocess.run([node, str(Path(__file__).with_name("key_scenario.mjs")), keyed_url, str(meshes_dir / "suzanne.obj"),
                    str(chromium), str(out), KEY], capture_output=True, text=True, timeout=300)
    results: dict[str, Any] = json.loads((out / "results.json").read_text())
    assert "failed" not in results, results["failed"]
    return results


def test_without_a_key_the_page_shows_the_401s(seen: dict[str, Any]) -> None:
    assert "API key" in seen["without_key"]["preset_error"]
    assert "API key" in seen["without_key"]["mesh_error"]


def test_with_the_key_typed_in_the_page_renders(seen: dict[str, Any]) -> None:
    assert "technical" in seen["with_key"]["presets"]
    assert seen["with_key"]["image"] == 800


def test_the_key_travels_only_in_the_authorization_header(seen: dict[str, Any]) -> None:
    assert seen["requests"]["urls_with_key"] == 0
    assert "/v1/meshes" in seen["requests"]["authorized"] and "/v1/presets" in seen["requests"]["authorized"]
    assert seen["with_key"]["storage"] == "{}{}" and seen["with_key"]["cookies"] == 0
    assert KEY not in seen["with_key"]["location"]
    curl = seen["with_key"]["curl"]
    assert KEY not in curl and "$INKMESH_API_KEY" in curl

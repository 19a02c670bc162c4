"""service/http/webui.py and service/routes/samples.py: the built front end at / and the sample
meshes, beside the API (no render workers needed: the lifespan is not started)."""

from __future__ import annotations

import asyncio
import re
from pathlib import Path

import httpx
import pytest
from fastapi import FastAPI
from webtools import WEB

from service.app import create_app
from service.settings import Settings


class Client:
    """Requests straight into the ASGI app (httpx's ASGITransport; no lifespan, no workers)."""

    def __init__(self, app: FastAPI) -> None:
        self.app = app

    def request(self, method: str, path: str) -> httpx.Response:
        async def go() -> httpx.Response:
            transport = httpx.ASGITransport(app=self.app)
            async with httpx.AsyncClient(transport=transport, base_url="http://inkmesh.test") as c:
                return await c.request(method, path)
        return asyncio.run(go())

    def get(self, path: str) -> httpx.Response:
        return self.request("GET", path)


def client(tmp_path: Path, **overrides: object) -> Client:
    values: dict[str, object] = dict(workers=1, store_dir=tmp_path / "store", log_level="warning")
    values.update(overrides)
    return Client(create_app(Settings(**values)))  # type: ignore[arg-type]


@pytest.fixture
def samples(tmp_path: Path) -> Path:
    folder = tmp_path / "samples"
    folder.mkdir()
    (folder / "b-cube.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (folder / "a-tri.STL").write_bytes(b"solid t\nendsolid t\n")
    (folder / "notes.txt").write_text("not a mesh")
    (folder / "sub.obj").mkdir()
    (tmp_path / "secret.obj").write_text("outside the samples directory")
    return folder


def test_the_page_and_its_hashed_assets_are_served(tmp_path: Path) -> None:
    c = client(tmp_path, web_dir=WEB / "dist")
    page = c.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert page.headers["cache-control"] == "no-cache"
    scripts = re.findall(r'src="(/assets/[^"]+\.js)"', page.text)
    assert scripts, page.text
    asset = c.get(scripts[0])
    assert asset.status_code == 200 and "javascript" in asset.headers["content-type"]
    assert asset.headers["cache-control"] == "public, max-age=31536000, immutable"
    assert c.get("/assets/missing.js").status_code == 404


def test_the_api_keeps_its_paths_and_problem_404s_beside_the_page(tmp_path: Path) -> None:
    c = client(tmp_path, web_dir=WEB / "dist")
    paths = c.get("/openapi.json").json()["paths"]
    assert "/v1/meshes" in paths and "/" not in paths and "/samples" not in paths
    assert c.get("/docs").status_code == 200 and c.get("/healthz").json() == {"status": "ok"}
    for method in ("GET", "POST"):
        r = c.request(method, "/v1/nothing")
        assert r.status_code == 404 and r.headers["content-type"].startswith("application/problem+json")


def test_no_page_without_an_index_html(tmp_path: Path) -> None:
    for web_dir in (None, tmp_path):
        r = client(tmp_path, web_dir=web_dir).get("/")
        assert r.status_code == 404 and r.headers["content-type"].startswith("application/problem+json")


def test_samples_lists_only_mesh_files_directly_in_the_directory_sorted(tmp_path: Path, samples: Path) -> None:
    listed = client(tmp_path, samples_dir=samples).get("/samples").json()
    assert listed == [{"name": name, "bytes": (samples / name).stat().st_size, "url": f"/samples/{name}"}
                      for name in ("a-tri.STL", "b-cube.obj")]


def test_a_sample_is_served_by_name_and_nothing_else_is(tmp_path: Path, samples: Path) -> None:
    c = client(tmp_path, samples_dir=samples)
    r = c.get("/samples/b-cube.obj")
    assert r.status_code == 200 and r.content == (samples / "b-cube.obj").read_bytes()
    for name in ("notes.txt", "sub.obj", "..%2Fsecret.obj", "missing.obj"):
        r = c.get(f"/samples/{name}")
        assert r.status_code == 404, name
        assert r.headers["content-type"].startswith("application/problem+json")


def test_no_samples_when_the_setting_is_unset_or_missing(tmp_path: Path) -> None:
    assert client(tmp_path).get("/samples").json() == []
    assert client(tmp_path, samples_dir=tmp_path / "nope").get("/samples").json() == []

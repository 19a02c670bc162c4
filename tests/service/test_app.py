"""create_app: CORS from settings (no workers needed: these requests never reach the pool,
so the app is called in-process without its lifespan)."""

from __future__ import annotations

import asyncio
from pathlib import Path

import httpx

from service.app import create_app
from service.settings import Settings

PREFLIGHT = {"Access-Control-Request-Method": "POST"}


def call(settings: Settings, method: str, path: str, headers: dict[str, str]) -> httpx.Response:
    async def go() -> httpx.Response:
        transport = httpx.ASGITransport(app=create_app(settings))
        async with httpx.AsyncClient(transport=transport, base_url="http://inkmesh") as client:
            return await client.request(method, path, headers=headers)

    return asyncio.run(go())


def test_cors_allows_the_configured_origin_only(tmp_path: Path) -> None:
    settings = Settings(workers=1, store_dir=tmp_path, cors_origins=["https://app.example"])
    ok = call(settings, "OPTIONS", "/v1/render", {"Origin": "https://app.example", **PREFLIGHT})
    assert ok.status_code == 200
    assert ok.headers["access-control-allow-origin"] == "https://app.example"
    other = call(settings, "OPTIONS", "/v1/render", {"Origin": "https://evil.example", **PREFLIGHT})
    assert "access-control-allow-origin" not in other.headers


def test_cors_is_off_by_default(tmp_path: Path) -> None:
    r = call(Settings(workers=1, store_dir=tmp_path), "GET", "/healthz", {"Origin": "https://app.example"})
    assert r.status_code == 200 and "access-control-allow-origin" not in r.headers

"""Rate limits over a live server: the request budget per key (reads included) and per
client address with keys off, the render cap per key; 429 problem+json with Retry-After and
RateLimit headers, and recovery once the window frees up."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx
import pytest
from keyed import keyed, keys_file
from liveserver import (
    CUBE,
    SMALL,
    LiveServer,
    assert_problem,
    assert_still_serves,
    base_settings,
    start_server,
    stop_server,
)

LIMITS = {"alice": {"rate_per_s": 1.5, "burst": 3}, "bob": {"max_concurrent": 1}}


@pytest.fixture(scope="module")
def limited(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    directory = tmp_path_factory.mktemp("limited")
    live = start_server(base_settings(directory / "store", workers=2, api_keys_file=keys_file(directory, LIMITS)))
    yield live
    stop_server(live)


def test_a_key_over_its_budget_is_429_with_the_headers_and_recovers(limited: LiveServer) -> None:
    with keyed(limited, "alice") as alice:
        time.sleep(2.1)  # a fresh window
        answers = [alice.get("/v1/presets") for _ in range(3)]
        assert [r.status_code for r in answers] == [200] * 3
        assert answers[0].headers["ratelimit-policy"] == '"requests";q=3;w=2'
        assert answers[0].headers["ratelimit"].startswith('"requests";r=2;t=')
        refused = alice.post("/v1/render", files={"mesh": ("cube.obj", CUBE)})  # any /v1 route draws
        body = assert_problem(refused, 429, "request budget", "3 requests per 2 s")
        retry = int(refused.headers["retry-after"])
        assert 1 <= retry <= 2 and body["retry_after_s"] == retry
        assert refused.headers["ratelimit-policy"] == '"requests";q=3;w=2'
        assert refused.headers["ratelimit"] == f'"requests";r=0;t={retry}'
        assert body["type"] == "urn:inkmesh:problem:rate-limited"
        with keyed(limited, "bob") as bob:
            assert bob.get("/v1/presets").status_code == 200  # another key, another budget
        time.sleep(retry + 0.1)
        assert_still_serves(alice)
    assert limited.metric("inkmesh_rate_limited_total", limit="requests") >= 1


def test_a_key_at_its_render_cap_is_429_while_reads_go_on(limited: LiveServer) -> None:
    with keyed(limited, "bob") as bob, ThreadPoolExecutor(1) as executor:
        slow = executor.submit(bob.post, "/v1/render", files={"mesh": ("cube.obj", CUBE)},
                               data={"params": json.dumps(SMALL)}, headers={"X-Inkmesh-Fault": "sleep:1.5"})
        limited.wait_for("inkmesh_workers_busy", 1)
        refused = bob.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(SMALL)})
        body = assert_problem(refused, 429, "1 renders or uploads in flight")
        assert refused.headers["retry-after"] == "1" and body["retry_after_s"] == 1
        assert refused.headers["ratelimit-policy"] == '"renders";q=1'
        assert bob.get("/v1/presets").status_code == 200
        assert slow.result().status_code == 200
        assert_still_serves(bob)
    assert limited.metric("inkmesh_rate_limited_total", limit="renders") >= 1


def test_with_keys_off_the_budget_is_per_client_address(tmp_path: Path) -> None:
    live = start_server(base_settings(tmp_path, workers=1, rate_per_s=1, rate_burst=2))
    try:
        with live.client() as client:
            assert [client.get("/v1/presets").status_code for _ in range(2)] == [200, 200]
            assert_problem(client.get("/v1/presets"), 429, "request budget")
            assert client.get("/healthz").status_code == 200  # only /v1 draws
            time.sleep(int(client.get("/v1/presets").headers["retry-after"]) + 0.1)
            assert client.get("/v1/presets").status_code == 200
    finally:
        stop_server(live)


def test_a_service_without_limits_sends_no_ratelimit_headers(client: httpx.Client) -> None:
    r = client.get("/v1/presets")
    assert r.status_code == 200 and "ratelimit" not in r.headers

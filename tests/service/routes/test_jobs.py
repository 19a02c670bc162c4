"""Long work: the request-pixel limit, deadlines that grow with the views, and async jobs
(``Prefer: respond-async``): growing progress, the same bytes as the synchronous call,
cancellation, failures, unknown ids. The ``frame_sleep:S`` fault slows each view down so
progress can be watched."""

from __future__ import annotations

import json
import time
from typing import Any

import httpx
from liveserver import CUBE, LiveServer, assert_problem, assert_still_serves

from api_schemas.request import RenderRequest
from service.jobs.respond import wants_async
from service.pool.deadline import deadline_s
from service.pool.protocol import Job
from service.settings import Settings

ASYNC = {"Prefer": "respond-async"}
SPRITE = {"turntable": {"frames": 10}, "output": {"width": 48, "height": 40, "layout": "sprite", "antialias": 1}}


def post(client: httpx.Client, params: object, *, headers: dict[str, str] | None = None,
         mesh: bytes = CUBE) -> httpx.Response:
    return client.post("/v1/render", files={"mesh": ("cube.obj", mesh)},
                       data={"params": json.dumps(params)}, headers=headers or {})


def poll(client: httpx.Client, location: str, until: set[str], timeout: float = 60.0) -> list[dict[str, Any]]:
    seen = []
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        status = client.get(location).json()
        seen.append(status)
        if status["state"] in until:
            return seen
        time.sleep(0.03)
    raise AssertionError(f"job {location} not {until} after {timeout} s: {seen[-1]}")


def test_an_async_turntable_reports_growing_progress_and_returns_the_sync_bytes(client: httpx.Client) -> None:
    r = post(client, SPRITE, headers={**ASYNC, "X-Inkmesh-Fault": "frame_sleep:0.15"})
    assert r.status_code == 202, r.text
    location = r.headers["location"]
    assert location.startswith("/v1/jobs/") and r.headers["preference-applied"] == "respond-async"
    assert r.json()["state"] == "queued" and r.json()["progress"] == {"done": 0, "total": 10}
    assert 3590 <= r.json()["expires_in_s"] <= 3600, "kept INKMESH_JOB_TTL_S (default 3600 s)"
    seen = poll(client, location, {"done", "failed"})
    done = [s["progress"]["done"] for s in seen]
    assert seen[-1]["state"] == "done" and done[-1] == 10
    assert done == sorted(done), "progress never goes back"
    assert len({d for d in done if 0 < d < 10}) >= 3, f"progress grows frame by frame: {done}"
    assert "running" in {s["state"] for s in seen}
    final = seen[-1]
    assert final["result"] == location + "/result" and final["media_type"] == "image/png"
    result = client.get(final["result"])
    sync = post(client, SPRITE)
    assert result.status_code == 200 and result.headers["content-type"] == "image/png"
    assert result.content == sync.content, "the job's bytes are the synchronous call's"
    assert result.headers["x-inkmesh-sprite"] == sync.headers["x-inkmesh-sprite"]


def test_a_stored_mesh_renders_as_a_job_too(client: httpx.Client) -> None:
    mesh_id = client.post("/v1/meshes", files={"mesh": ("cube.obj", CUBE)}).json()["id"]
    params = {"turntable": {"frames": 3}, "output": {"width": 32, "height": 32, "format": "webp"}}
    r = client.post(f"/v1/meshes/{mesh_id}/render", json=params, headers=ASYNC)
    assert r.status_code == 202, r.text
    final = poll(client, r.headers["location"], {"done", "failed"})[-1]
    assert final["state"] == "done" and final["media_type"] == "image/webp"
    sync = client.post(f"/v1/meshes/{mesh_id}/render", json=params)
    assert client.get(final["result"]).content == sync.content


def test_a_cancelled_job_stops_between_views_and_frees_its_worker(client: httpx.Client, server: LiveServer) -> None:
    restarts = server.metric("inkmesh_worker_restarts_total")
    params = {"turntable": {"frames": 36}, "output": {"width": 32, "height": 32, "layout": "sprite"}}
    r = post(client, params, headers={**ASYNC, "X-Inkmesh-Fault": "frame_sleep:0.25"})
    location = r.headers["location"]
    end = time.monotonic() + 30
    while client.get(location).json()["progress"]["done"] < 2 and time.monotonic() < end:
        time.sleep(0.05)
    cancelled = client.delete(location)
    assert cancelled.status_code == 200 and cancelled.json()["state"] == "cancelled"
    at_cancel = cancelled.json()["progress"]["done"]
    time.sleep(1.0)  # 4 more views' worth
    later = client.get(location).json()
    assert later["state"] == "cancelled" and later["progress"]["done"] <= at_cancel + 1 and later["result"] is None
    assert_problem(client.get(location + "/result"), 409, "cancelled")
    assert client.delete(location).json()["state"] == "cancelled", "cancelling again changes nothing"
    assert server.metric("inkmesh_worker_restarts_total") == restarts, "the worker stopped, not killed"
    assert_still_serves(client)


def test_a_failing_job_keeps_the_problem_it_would_have_answered(client: httpx.Client) -> None:
    r = post(client, SPRITE, headers=ASYNC, mesh=b"v 0 0 0\nv 1 0 0\nf 1 2 9\n")
    assert r.status_code == 202
    final = poll(client, r.headers["location"], {"done", "failed"})[-1]
    assert final["state"] == "failed" and final["error"]["status"] == 400
    assert "index" in final["error"]["detail"] or "vertex" in final["error"]["detail"]
    assert_problem(client.get(final["id"].join(["/v1/jobs/", "/result"])), 409, "failed")


def test_an_async_request_whose_etag_matches_is_a_304_without_a_job(client: httpx.Client) -> None:
    etag = post(client, SPRITE).headers["etag"]
    r = post(client, SPRITE, headers={**ASYNC, "If-None-Match": etag})
    assert r.status_code == 304 and r.headers["etag"] == etag and "location" not in r.headers


def test_unknown_and_malformed_job_ids(client: httpx.Client) -> None:
    assert_problem(client.get("/v1/jobs/" + "0" * 32), 404, "no job with id")
    assert_problem(client.delete("/v1/jobs/" + "0" * 32), 404, "no job with id")
    assert client.get("/v1/jobs/nope").status_code == 422
    assert_still_serves(client)


def test_bad_params_are_refused_before_a_job_is_made(client: httpx.Client) -> None:
    assert_problem(post(client, {"turntable": {}, "output": {"layout": "single"}}, headers=ASYNC), 422, "output.layout")


def test_too_many_request_pixels_is_413_naming_the_limit(tight_server: LiveServer) -> None:
    with tight_server.client() as c:
        params = {"turntable": {"frames": 5}, "output": {"width": 512, "height": 512, "layout": "sprite"}}
        for headers in ({}, ASYNC):
            assert_problem(post(c, params, headers=headers), 413, "INKMESH_MAX_REQUEST_PIXELS", "1,310,720",
                           "5 views of 512x512")
        assert post(c, {"turntable": {"frames": 4}, "output": {"width": 512, "height": 512, "antialias": 1,
                                                               "layout": "sprite"}}).status_code == 200
        assert_still_serves(c)


def test_the_deadline_grows_with_the_views(tight_server: LiveServer) -> None:
    # 3 s deadline, + 5 s per further view: 5 views of 0.9 s each (4.5 s) are within 23 s
    with tight_server.client() as c:
        params = {"turntable": {"frames": 5}, "output": {"width": 32, "height": 32, "layout": "sprite"}}
        r = post(c, params, headers={"X-Inkmesh-Fault": "frame_sleep:0.9"})
        assert r.status_code == 200, r.text  # one view's 3 s would have cut it off (a 504)
        assert_still_serves(c)


def test_prefer_respond_async_is_found_among_other_preferences() -> None:
    assert wants_async("respond-async") and wants_async("wait=10, Respond-Async") and wants_async("respond-async; x=1")
    assert not wants_async(None) and not wants_async("") and not wants_async("return=minimal")


def test_deadline_is_the_render_timeout_plus_the_frame_timeout_per_further_view() -> None:
    settings = Settings(render_timeout_s=30.0, frame_timeout_s=5.0)
    one = RenderRequest()
    spin = RenderRequest.model_validate({"turntable": {"frames": 36}})
    assert deadline_s(settings, Job("render", "m", "obj", None, one)) == 30.0
    assert deadline_s(settings, Job("render", "m", "obj", None, spin)) == 30.0 + 35 * 5.0
    assert deadline_s(settings, Job("stats", "m", "obj", None, None)) == 30.0

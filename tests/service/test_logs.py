"""service.logs: context fields on every record, the JSON line format, and request ids end
to end through ``inkmesh serve`` with INKMESH_LOG_FORMAT=json (API and worker lines)."""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import httpx
from liveserver import CUBE, SMALL, free_port
from readiness import wait_ready

from service.logs import ContextFilter, JsonFormatter, RequestContext, current


def record(message: str, **extra: object) -> logging.LogRecord:
    rec = logging.LogRecord("inkmesh.test", logging.WARNING, __file__, 1, message, (), None)
    for name, value in extra.items():
        setattr(rec, name, value)
    return rec


def test_a_record_takes_the_fields_of_the_current_request() -> None:
    token = current.set(RequestContext("abc", route="/v1/render", mesh_id="m" * 64, key="alice"))
    try:
        rec = record("hello")
        ContextFilter(worker=3).filter(rec)
    finally:
        current.reset(token)
    line = json.loads(JsonFormatter().format(rec))
    assert line["request_id"] == "abc" and line["route"] == "/v1/render" and line["key"] == "alice"
    assert line["worker"] == 3 and line["level"] == "warning" and line["message"] == "hello"
    assert line["time"].endswith("Z")


def test_fields_a_record_brings_win_over_the_context() -> None:
    rec = record("crash", request_id="job-7", worker=1)
    ContextFilter().filter(rec)
    line = json.loads(JsonFormatter().format(rec))
    assert line["request_id"] == "job-7" and line["worker"] == 1 and "key" not in line


def test_request_ids_reach_the_response_the_problem_and_every_log_line(tmp_path: Path) -> None:
    port = free_port()
    env = {**os.environ, "INKMESH_STORE_DIR": str(tmp_path / "store"), "INKMESH_LOG_FORMAT": "json",
           "INKMESH_LOG_LEVEL": "info", "INKMESH_WORKERS": "1", "INKMESH_PORT": str(port)}
    exe = Path(sys.executable).with_name("inkmesh")
    proc = subprocess.Popen([str(exe), "serve"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_ready(url, timeout_s=90, alive=lambda: None if proc.poll() is None else f"exit {proc.poll()}")
        ok = httpx.post(url + "/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(SMALL)},
                        headers={"X-Request-ID": "trace-ok.1"}, timeout=30)
        assert ok.status_code == 200 and ok.headers["x-request-id"] == "trace-ok.1"
        bad = httpx.post(url + "/v1/render", files={"mesh": ("junk.obj", b"not a mesh")},
                         headers={"X-Request-ID": "trace-bad:2"}, timeout=30)
        assert bad.status_code == 400 and bad.json()["request_id"] == "trace-bad:2"
        assert bad.headers["x-request-id"] == "trace-bad:2"
        hostile = httpx.get(url + "/healthz", headers={"X-Request-ID": "no spaces\tor tabs " + "x" * 200})
        made = hostile.headers["x-request-id"]
        assert len(made) == 32 and all(c in "0123456789abcdef" for c in made)
        unknown = httpx.get(url + "/nowhere", headers={"X-Request-ID": "r-404"})
        assert unknown.json()["request_id"] == "r-404"
    finally:
        proc.terminate()
        output, _ = proc.communicate(timeout=60)
    lines = [json.loads(line) for line in output.splitlines() if line.startswith("{")]
    assert lines and len(lines) == len(output.splitlines()), output  # every line is JSON
    ok_lines = [line for line in lines if line.get("request_id") == "trace-ok.1"]
    access = [line for line in ok_lines if line["logger"] == "inkmesh.access"]
    assert len(access) == 1 and access[0]["route"] == "/v1/render" and access[0]["status"] == 200
    assert access[0]["duration_ms"] > 0 and len(access[0]["mesh_id"]) == 64
    worker = [line for line in ok_lines if line["logger"] == "inkmesh.worker"]
    assert worker and worker[0]["worker"] == 0 and worker[0]["mesh_id"] == access[0]["mesh_id"]
    bad_lines = {line["logger"] for line in lines if line.get("request_id") == "trace-bad:2"}
    assert {"inkmesh.access", "inkmesh.worker"} <= bad_lines

"""``inkmesh serve`` re-reads INKMESH_API_KEYS_FILE on SIGHUP: a new key works, a removed
one is 401, and a broken file keeps the keys in force."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
from keyed import KEYS, keys_file
from liveserver import free_port
from readiness import wait_ready

from service.keys import hash_key


def wait_for_status(url: str, key: str, status: int, timeout: float = 20.0) -> None:
    end = time.monotonic() + timeout
    while True:
        got = httpx.get(url + "/v1/presets", headers={"X-API-Key": key}, timeout=10).status_code
        if got == status:
            return
        assert time.monotonic() < end, f"still {got}, not {status}"
        time.sleep(0.1)


def test_sighup_reloads_the_keys_file(tmp_path: Path) -> None:
    path = keys_file(tmp_path)
    port = free_port()
    env = {**os.environ, "INKMESH_STORE_DIR": str(tmp_path / "store"), "INKMESH_API_KEYS_FILE": str(path),
           "INKMESH_WORKERS": "1", "INKMESH_PORT": str(port), "INKMESH_LOG_LEVEL": "info"}
    exe = Path(sys.executable).with_name("inkmesh")
    proc = subprocess.Popen([str(exe), "serve"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_ready(url, timeout_s=90, alive=lambda: None if proc.poll() is None else f"exit {proc.poll()}")
        wait_for_status(url, KEYS["alice"], 200)
        wait_for_status(url, "carol-key", 401)
        path.write_text(json.dumps({"carol": {"sha256": hash_key("carol-key")}}), encoding="utf-8")
        proc.send_signal(signal.SIGHUP)
        wait_for_status(url, "carol-key", 200)
        wait_for_status(url, KEYS["alice"], 401)
        path.write_text("{not json", encoding="utf-8")
        proc.send_signal(signal.SIGHUP)
        time.sleep(0.5)
        wait_for_status(url, "carol-key", 200)  # a broken file changes nothing
        assert proc.poll() is None
    finally:
        proc.terminate()
        output, _ = proc.communicate(timeout=60)
    assert "API keys reloaded" in output and "API keys not reloaded" in output, output
    assert "carol-key" not in output and KEYS["alice"] not in output  # keys never logged


def test_serve_refuses_a_bad_keys_file_with_the_reason(tmp_path: Path) -> None:
    path = tmp_path / "keys.json"
    path.write_text('{"alice": {"sha256": "nothex"}}', encoding="utf-8")
    env = {**os.environ, "INKMESH_API_KEYS_FILE": str(path), "INKMESH_WORKERS": "1"}
    exe = Path(sys.executable).with_name("inkmesh")
    done = subprocess.run([str(exe), "serve", "--port", str(free_port())], env=env, capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 2
    assert "INKMESH_API_KEYS_FILE" in done.stderr and "alice.sha256" in done.stderr
    assert "Traceback" not in done.stderr

"""``inkmesh serve``: the real command, configured by INKMESH_* variables and flags,
shutting down gracefully on SIGTERM (an in-flight render still completes)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import httpx
from liveserver import CUBE, SMALL, free_port


def test_serve_starts_on_the_flags_and_drains_in_flight_renders_on_sigterm(tmp_path: Path) -> None:
    port = free_port()
    env = {**os.environ, "INKMESH_STORE_DIR": str(tmp_path / "store"), "INKMESH_FAULT_INJECTION": "true",
           "INKMESH_LOG_LEVEL": "warning", "INKMESH_WORKERS": "2"}
    exe = Path(sys.executable).with_name("inkmesh")
    proc = subprocess.Popen([str(exe), "serve", "--port", str(port), "--workers", "1"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 90
        while True:
            try:
                ready = httpx.get(url + "/readyz", timeout=5)
                if ready.status_code == 200:
                    break
            except httpx.TransportError:
                pass
            assert time.monotonic() < deadline and proc.poll() is None, "inkmesh serve did not become ready"
            time.sleep(0.1)
        assert len(ready.json()["workers"]) == 1  # --workers beats INKMESH_WORKERS
        result: dict[str, httpx.Response] = {}

        def slow() -> None:
            result["r"] = httpx.post(url + "/v1/render", files={"mesh": ("cube.obj", CUBE)},
                                     data={"params": json.dumps(SMALL)},
                                     headers={"X-Inkmesh-Fault": "sleep:1.5"}, timeout=30)

        thread = threading.Thread(target=slow)
        thread.start()
        while "inkmesh_workers_busy 1.0" not in httpx.get(url + "/metrics", timeout=5).text:
            time.sleep(0.02)
        proc.send_signal(signal.SIGTERM)
        thread.join(30)
        assert result["r"].status_code == 200
        output, _ = proc.communicate(timeout=30)
        # uvicorn re-raises the signal it handled once shut down: killed by SIGTERM, cleanly
        assert proc.returncode in (0, -signal.SIGTERM), output
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert "Traceback" not in output, output

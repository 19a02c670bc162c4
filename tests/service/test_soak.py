"""The soak benchmark's short run: 30 s, 4 clients, 2 workers, a worker SIGKILLed every
10 s; no request lost, none answered outside its expected set, no 500, the server's RSS
steady. Marked ``soak`` (``-m "not soak"`` leaves it out); bench/soak.py runs the long one."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

SOAK = Path(__file__).resolve().parents[2] / "bench" / "soak.py"


@pytest.mark.soak
def test_thirty_seconds_of_mixed_load_with_worker_kills_lose_nothing() -> None:
    done = subprocess.run([sys.executable, str(SOAK), "--duration", "30", "--clients", "4", "--workers", "2",
                           "--kill-every", "10"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "all targets met" in done.stdout, done.stdout
    kills = re.search(r"\((\d+) kills\)", done.stdout)
    assert kills is not None and int(kills.group(1)) >= 2, done.stdout

"""A bench's child process in a code tree of its own (this checkout, or a ``--baseline``):
one JSON request a line on its stdin, one JSON reply a line on its stdout. Used by
``mesh_growth.py`` and ``vector_bench.py`` to time two trees interleaved in one run."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any


class TreeChild:
    """``script --child [args]`` run with ``PYTHONPATH=tree`` (and ``env``) from ``tree``;
    its first line (a readiness reply) is kept as ``ready``."""

    def __init__(self, label: str, tree: Path, script: Path, args: list[str], env: dict[str, str]) -> None:
        self.label = label
        self.proc = subprocess.Popen([sys.executable, str(script.resolve()), "--child", *args], cwd=tree,
                                     env={**os.environ, **env, "PYTHONPATH": str(tree)},
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        self.ready = self.ask()

    def ask(self, request: Any = None) -> Any:
        """Send ``request`` (None: send nothing) and read one reply."""
        assert self.proc.stdin is not None and self.proc.stdout is not None
        if request is not None:
            self.proc.stdin.write(json.dumps(request) + "\n")
            self.proc.stdin.flush()
        reply = self.proc.stdout.readline()
        if not reply:
            raise RuntimeError(f"{self.label}: the child process died (out of memory?)")
        return json.loads(reply)

    def close(self) -> None:
        assert self.proc.stdin is not None
        self.proc.stdin.close()
        self.proc.wait()

"""A bench's child process in a code tree of its own (this checkout, or a ``--baseline``):
one JSON request a line on its stdin, one JSON reply a line on its stdout. Used by
``mesh_growth.py``, ``vector_bench.py``, ``styled_bench.py`` and ``render_bench.py`` to time
two trees interleaved in one run; :func:`interleaved` is the rounds the vector and styled benches share."""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
from collections.abc import Sequence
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


def interleaved(trees: Sequence[TreeChild], cases: Sequence[str], rounds: int
                ) -> tuple[dict[tuple[str, str], float], dict[tuple[str, str], float]]:
    """Ask every tree for every case once (warm-up: loads, lazily computed features, shader
    JIT), then ``rounds`` times, the trees taking turns per case; each reply is ``[wall s,
    CPU s]``. Closes the trees. Returns the wall and CPU medians in ms per ``(label, case)``."""
    for tree in trees:
        for case in cases:
            tree.ask(case)
    times: dict[tuple[str, str], list[list[float]]] = {(t.label, c): [] for t in trees for c in cases}
    for _ in range(rounds):
        for case in cases:
            for tree in trees:
                times[tree.label, case].append(tree.ask(case))
    for tree in trees:
        tree.close()
    wall = {key: 1000 * statistics.median(w for w, _ in runs) for key, runs in times.items()}
    cpu = {key: 1000 * statistics.median(c for _, c in runs) for key, runs in times.items()}
    return wall, cpu

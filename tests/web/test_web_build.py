"""web/dist, the committed front end the service serves, is what web/'s sources build to
(TypeScript checked, then Vite): rebuilt into a temp dir and compared file by file."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from webtools import WEB


def tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_web_dist_is_the_build_of_the_sources(node: str, tmp_path: Path) -> None:
    npm = shutil.which("npm")
    assert npm is not None, "npm not found: run scripts/setup_test.sh"
    out = tmp_path / "dist"
    proc = subprocess.run([npm, "run", "--silent", "build", "--", "--outDir", str(out), "--emptyOutDir",
                           "--logLevel", "warn"], cwd=WEB, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"the web build failed:\n{proc.stdout}\n{proc.stderr}"
    built, committed = tree(out), tree(WEB / "dist")
    if built != committed:
        changed = sorted(set(built) ^ set(committed)) or [k for k in built if built[k] != committed.get(k)]
        pytest.fail("web/dist is stale: run `npm run build` in web/ and commit web/dist "
                    f"(differs in: {', '.join(changed)})")

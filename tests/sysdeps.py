"""System packages some tests need (podman, redis-server), installed on first use.

Policy: a missing Debian package is installed with ``apt-get`` (as root, or through
passwordless ``sudo``). If it cannot be installed, the test is skipped on a developer's
machine, with the command to run, and fails under CI (``CI`` set), where every test must run.
"""

from __future__ import annotations

import os
import shutil
import subprocess

import pytest

_updated = False


def on_ci() -> bool:
    return os.environ.get("CI", "").lower() not in ("", "0", "false", "no")


def missing_packages(packages: list[str]) -> list[str]:
    missing = []
    for pkg in packages:
        status = subprocess.run(["dpkg-query", "-W", "-f=${Status}", pkg], capture_output=True, text=True)
        if "install ok installed" not in status.stdout:
            missing.append(pkg)
    return missing


def unavailable(reason: str) -> None:
    """Skip (developer machine) or fail (CI) with ``reason``."""
    if on_ci():
        pytest.fail(f"{reason} (CI must run every test)", pytrace=False)
    pytest.skip(reason)


def ensure_apt(packages: list[str], *, purpose: str) -> None:
    """Install those of ``packages`` that are missing, or skip/fail as the policy says."""
    global _updated
    if shutil.which("dpkg-query") is None:
        unavailable(f"{purpose} needs the Debian packages {' '.join(packages)}, and this is not a Debian system")
    missing = missing_packages(packages)
    if not missing:
        return
    prefix: list[str] = []
    if os.geteuid() != 0:
        if shutil.which("sudo") is None or subprocess.run(["sudo", "-n", "true"], capture_output=True).returncode:
            unavailable(f"{purpose} needs: sudo apt-get install {' '.join(missing)}")
        prefix = ["sudo", "-n"]
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    steps = [] if _updated else [[*prefix, "apt-get", "update", "-qq"]]
    steps.append([*prefix, "apt-get", "install", "-y", "-qq", "--no-install-recommends", *missing])
    for cmd in steps:
        done = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
        if done.returncode:
            pytest.fail(f"{purpose}: `{' '.join(cmd)}` failed ({done.returncode}):\n{done.stderr[-3000:]}",
                        pytrace=False)
    _updated = True

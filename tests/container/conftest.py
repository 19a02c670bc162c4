"""Fixtures of the container tests: the image (built once per session) and a container.

The tests that use them are marked ``container``. The tools are installed with apt-get when missing
(see ``tests/sysdeps.py`` for the skip-or-fail policy: under CI they must run). Deselect
them locally with ``-m "not container"``.
"""

from __future__ import annotations

import socket
import time
import uuid
from collections.abc import Iterator

import httpx
import podman_harness as harness
import pytest
from podman_harness import REPO, Container, Image
from sysdeps import ensure_apt, unavailable

IMAGE = "localhost/inkmesh:test"
READY_TIMEOUT_S = 180.0


@pytest.fixture(scope="session")
def image() -> Image:
    """The repository's Dockerfile built with podman from a locally made Debian base."""
    ensure_apt(harness.PACKAGES, purpose="the container tests (rootful podman)")
    info = harness.podman("info", "--format", "{{.Store.GraphDriverName}}", check=False, timeout=120)
    if info.returncode:
        unavailable(f"podman does not work here:\n{info.stderr[-2000:]}")
    t0 = time.monotonic()
    base, made = harness.ensure_base_image()
    harness.build_image(REPO, IMAGE, base)
    return Image(IMAGE, base, made, time.monotonic() - t0)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


@pytest.fixture(scope="module")
def container(image: Image) -> Iterator[Container]:
    """The image running with one worker, on host networking at a free loopback port, with a
    read-only root file system as in the Kubernetes manifests."""
    name = f"inkmesh-test-{uuid.uuid4().hex[:8]}"
    port = free_port()
    harness.podman(
        # read-only root, writable tmpfs where the pod has emptyDirs (deploy/k8s/deployment.yaml)
        "run", "-d", "--name", name, "--network=host", "--read-only",
        "--tmpfs", "/var/lib/inkmesh:rw,size=64m,U",  # U: owned by the image's user
        "-e", "INKMESH_HOST=127.0.0.1", "-e", f"INKMESH_PORT={port}", "-e", "INKMESH_WORKERS=1",
        "-e", "INKMESH_SHUTDOWN_GRACE_S=5", "-e", "INKMESH_LOG_LEVEL=info",
        image.tag,
    )
    live = Container(name, f"http://127.0.0.1:{port}")
    try:
        wait_ready(live)
        yield live
    finally:
        harness.podman("rm", "-f", "-t", "0", name, check=False)


def wait_ready(live: Container) -> None:
    end = time.monotonic() + READY_TIMEOUT_S
    while time.monotonic() < end:
        try:
            if httpx.get(live.url + "/readyz", timeout=5).status_code == 200:
                return
        except httpx.TransportError:
            pass
        state = harness.podman("inspect", "--format", "{{.State.Status}}", live.name, check=False).stdout.strip()
        if state not in ("running", "created", "configured"):
            raise AssertionError(f"container {live.name} is {state!r}:\n{live.logs()[-4000:]}")
        time.sleep(0.5)
    raise AssertionError(f"container not ready after {READY_TIMEOUT_S} s:\n{live.logs()[-4000:]}")

"""The Dockerfile, built with podman and run: it serves renders on Mesa llvmpipe as a
non-root user, reports its GL renderer, passes its HEALTHCHECK and stops gracefully."""

from __future__ import annotations

import io
import json
import re
import time
from pathlib import Path

import numpy as np
import podman_harness as harness
import pytest
from PIL import Image as PILImage
from podman_harness import Container, Image

pytestmark = pytest.mark.container

MAX_IMAGE_BYTES = 1_000_000_000


def test_image_runs_as_non_root_exposes_8000_and_has_no_build_tools(image: Image) -> None:
    inspect = json.loads(harness.podman("image", "inspect", image.tag).stdout)[0]
    config = inspect["Config"]
    assert config["User"] == "10001:10001"
    assert "8000/tcp" in config["ExposedPorts"]
    assert config["StopSignal"] == "SIGTERM"
    health = harness.podman("image", "inspect", "--format", "{{json .HealthCheck}}", image.tag).stdout
    assert "/healthz" in health, health
    assert inspect["Size"] < MAX_IMAGE_BYTES, f"image is {inspect['Size']:,} bytes"
    tools = harness.podman("run", "--rm", "--network=host", "--entrypoint", "sh", image.tag, "-c",
                           "for t in gcc cc c++ make ld pip pip3; do command -v $t; done; true").stdout
    assert tools.strip() == "", f"build tools in the final image: {tools}"


def test_the_source_is_a_small_layer_above_the_dependencies(image: Image) -> None:
    """A change to the source rebuilds and ships only the package's own layer."""
    layers = json.loads(harness.podman("history", "--format", "json", image.tag).stdout)
    sizes = {h["CreatedBy"].rsplit(" in ", 1)[-1].strip(): h["size"] for h in layers if " in /opt/" in h["CreatedBy"]}
    assert sizes.keys() == {"/opt/inkmesh", "/opt/inkmesh-app", "/opt/inkmesh-app/web/dist"}, sizes
    assert sizes["/opt/inkmesh-app"] + sizes["/opt/inkmesh-app/web/dist"] < 10 * 2**20 < sizes["/opt/inkmesh"], sizes
    order = [h["CreatedBy"] for h in layers]  # newest first
    app = next(i for i, c in enumerate(order) if c.rstrip().endswith("/opt/inkmesh-app"))
    deps = next(i for i, c in enumerate(order) if c.rstrip().endswith("/opt/inkmesh"))
    assert app < deps


def test_serves_a_shared_mesh_on_llvmpipe(container: Container, meshes_dir: Path) -> None:
    with container.client() as client:
        ready = client.get("/readyz")
        assert ready.status_code == 200, ready.text
        assert "llvmpipe" in (ready.json()["renderer"] or ""), ready.text
        params = {"preset": "toon", "output": {"width": 320, "height": 240}}
        r = client.post("/v1/render", files={"mesh": ("spot.obj", (meshes_dir / "spot.obj").read_bytes())},
                        data={"params": json.dumps(params)})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "image/png"
    assert "llvmpipe" in r.headers["X-Inkmesh-Renderer"]
    assert r.content.startswith(b"\x89PNG\r\n\x1a\n")
    PILImage.open(io.BytesIO(r.content)).verify()
    img = np.asarray(PILImage.open(io.BytesIO(r.content)).convert("RGB"))
    assert img.shape == (240, 320, 3)
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 3  # background, tones, lines: a drawing


def test_serves_the_web_front_end(container: Container) -> None:
    with container.client() as client:
        page = client.get("/")
    assert page.status_code == 200, page.text
    assert page.headers["content-type"].startswith("text/html")
    asset = re.search(r'(?:src|href)="(/assets/[^"]+)"', page.text)
    assert asset, page.text[:500]
    with container.client() as client:
        assert client.get(asset.group(1)).status_code == 200


def test_the_worker_process_is_not_root(container: Container) -> None:
    uid = harness.podman("exec", container.name, "id", "-u").stdout.strip()
    assert uid == "10001"


def test_healthcheck_passes(container: Container) -> None:
    done = harness.podman("healthcheck", "run", container.name, check=False)
    assert done.returncode == 0, done.stdout + done.stderr


def test_sigterm_stops_it_gracefully(container: Container) -> None:
    """Last in this module: the container fixture is shared."""
    t0 = time.monotonic()
    harness.podman("stop", "-t", "30", container.name)
    elapsed = time.monotonic() - t0
    code = harness.podman("inspect", "--format", "{{.State.ExitCode}}", container.name).stdout.strip()
    logs = container.logs()
    # uvicorn re-raises the signal after its graceful shutdown, so 143 (128 + SIGTERM) is the
    # exit status of a clean stop, as is 0; 137 would be podman's SIGKILL after the timeout.
    assert code in ("0", "143"), logs[-3000:]
    assert elapsed < 20, f"stop took {elapsed:.1f} s"
    assert "workers stopped" in logs and "Application shutdown complete" in logs, logs[-3000:]

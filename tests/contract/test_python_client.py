"""The generated Python client (clients/python, package inkmesh-client) against a live server."""

from __future__ import annotations

import io
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from images import png_size, svg_size
from inkmesh_client import Client
from inkmesh_client.api.jobs import cancel_job, get_job, get_job_result
from inkmesh_client.api.meshes import delete_mesh, get_mesh, render_mesh, upload_mesh
from inkmesh_client.api.presets import get_preset, list_presets
from inkmesh_client.api.render import render
from inkmesh_client.models import (
    JobStatus,
    MeshInfo,
    MeshUploadForm,
    Output,
    Problem,
    RenderForm,
    RenderRequest,
    Turntable,
    ValidationProblem,
    ViewCamera,
)
from inkmesh_client.types import File
from liveserver import LiveServer

REPO = Path(__file__).resolve().parents[2]
SIDE = 96


@pytest.fixture(scope="module")
def client(contract_server: LiveServer) -> Iterator[Client]:
    with Client(base_url=contract_server.url, timeout=httpx.Timeout(60.0)) as c:
        yield c


@pytest.fixture(scope="module")
def suzanne(client: Client, meshes_dir: Path) -> MeshInfo:
    data = (meshes_dir / "suzanne.obj").read_bytes()
    info = upload_mesh.sync(client=client, body=MeshUploadForm(mesh=File(io.BytesIO(data), "suzanne.obj")))
    assert isinstance(info, MeshInfo), info
    return info


def test_upload_returns_the_stats_and_the_stored_mesh_reads_back(client: Client, suzanne: MeshInfo) -> None:
    assert suzanne.format_ == "obj" and suzanne.faces > 0 and len(suzanne.id) == 64
    again = get_mesh.sync(suzanne.id, client=client)
    assert isinstance(again, MeshInfo) and again.id == suzanne.id and again.faces == suzanne.faces


@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_every_preset_renders_by_id(client: Client, suzanne: MeshInfo, fmt: str) -> None:
    presets = list_presets.sync(client=client)
    assert presets is not None and set(presets.additional_properties) >= {"toon", "technical"}
    for name, preset in presets.additional_properties.items():
        request = RenderRequest(preset=name, output=Output(format_=fmt, width=SIDE, height=SIDE))  # type: ignore[arg-type]
        response = render_mesh.sync_detailed(suzanne.id, client=client, body=request)
        plotter = preset.to_dict()["output"].get("units", "px") != "px"  # paper units: SVG only
        if plotter and fmt == "png":
            assert response.status_code == 422 and b"output.format" in response.content, (name, response.content[:300])
            continue
        assert response.status_code == 200, (name, response.content[:300])
        if plotter:  # an A4 page (the client sends its Output's own default units, px, over the preset's mm)
            root = ET.fromstring(response.content)
            assert (root.attrib["width"], root.attrib["height"]) in {("210mm", "297mm"), ("793.7", "1122.52")}, \
                (name, root.attrib)
            continue
        assert response.headers["content-type"] == ("image/png" if fmt == "png" else "image/svg+xml")
        size = png_size(response.content) if fmt == "png" else svg_size(response.content)
        side = 2 * SIDE if name == "three_view" else SIDE  # a drawing sheet: 2 × 2 tiles
        assert size == (side, side), (name, size)


def test_one_parameter_overrides_the_preset_in_a_multipart_render(client: Client, meshes_dir: Path) -> None:
    preset = get_preset.sync("technical", client=client)
    assert isinstance(preset, RenderRequest) and preset.output.width == 800  # type: ignore[union-attr]
    form = RenderForm(
        mesh=File(io.BytesIO((meshes_dir / "suzanne.obj").read_bytes()), "suzanne.obj"),
        params=RenderRequest(preset="technical", output=Output(width=120, height=72)),
    )
    image = render.sync(client=client, body=form)
    assert isinstance(image, File), image
    assert png_size(image.payload.read()) == (120, 72)


def test_a_multi_view_request_renders_a_sheet_and_an_animation(client: Client, suzanne: MeshInfo) -> None:
    views = [ViewCamera(name="front", azimuth=0.0), ViewCamera(name="side", azimuth=90.0, elevation=0.0)]
    request = RenderRequest(views=views, output=Output(layout="sheet", width=48, height=32, gap=4))
    response = render_mesh.sync_detailed(suzanne.id, client=client, body=request)
    assert response.status_code == 200, response.content[:300]
    assert png_size(response.content) == (2 * 48 + 4, 32)
    spin = RenderRequest(turntable=Turntable(frames=8, elevation=10.0),
                         output=Output(format_="webp", width=32, height=32))
    animation = render_mesh.sync_detailed(suzanne.id, client=client, body=spin)
    assert animation.status_code == 200 and animation.headers["content-type"] == "image/webp"
    assert animation.content[:4] == b"RIFF" and animation.content[8:12] == b"WEBP"


def test_an_async_job_reports_progress_and_returns_the_sync_bytes(client: Client, suzanne: MeshInfo) -> None:
    request = RenderRequest(turntable=Turntable(frames=4), output=Output(layout="sprite", width=32, height=32))
    accepted = render_mesh.sync(suzanne.id, client=client, body=request, prefer="respond-async")
    assert isinstance(accepted, JobStatus) and accepted.state == "queued" and accepted.progress.total == 4
    status = accepted
    for _ in range(600):
        polled = get_job.sync(accepted.id, client=client)
        assert isinstance(polled, JobStatus)
        status = polled
        if status.state in ("done", "failed"):
            break
        time.sleep(0.05)
    assert status.state == "done" and status.progress.done == 4, status
    result = get_job_result.sync_detailed(accepted.id, client=client)
    sync = render_mesh.sync_detailed(suzanne.id, client=client, body=request)
    assert result.status_code == 200 and result.content == sync.content
    cancelled = cancel_job.sync(accepted.id, client=client)
    assert isinstance(cancelled, JobStatus) and cancelled.state == "done", "a finished job stays as it is"


def test_a_bad_mesh_is_a_typed_400(client: Client) -> None:
    form = MeshUploadForm(mesh=File(io.BytesIO(b"v 0 0 0\nv 1 0 0\nf 1 2 9\n"), "broken.obj"))
    problem = upload_mesh.sync(client=client, body=form)
    assert isinstance(problem, Problem), problem
    assert problem.status == 400 and problem.type_ == "urn:inkmesh:problem:invalid-mesh"
    assert problem.detail


def test_invalid_params_are_a_typed_422_naming_the_field(client: Client, suzanne: MeshInfo) -> None:
    problem = render_mesh.sync(suzanne.id, client=client, body=RenderRequest(output=Output(width=0)))
    assert isinstance(problem, ValidationProblem), problem
    assert problem.status == 422 and problem.type_ == "urn:inkmesh:problem:invalid-params"
    assert [e.loc for e in problem.errors] == [["body", "output", "width"]]


def test_a_deleted_mesh_is_a_typed_404(client: Client, meshes_dir: Path) -> None:
    data = (meshes_dir / "suzanne.obj").read_bytes() + b"\n# a copy to delete\n"
    info = upload_mesh.sync(client=client, body=MeshUploadForm(mesh=File(io.BytesIO(data), "copy.obj")))
    assert isinstance(info, MeshInfo)
    assert delete_mesh.sync_detailed(info.id, client=client).status_code == 204
    gone = get_mesh.sync(info.id, client=client)
    assert isinstance(gone, Problem) and gone.status == 404


def test_the_client_installs_as_inkmesh_client(tmp_path: Path) -> None:
    """``pip install clients/python`` gives an importable inkmesh_client (with its py.typed)."""
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps",
                    "--target", str(tmp_path / "site"), str(REPO / "clients" / "python")],
                   check=True, capture_output=True, timeout=300)
    probe = ("import inkmesh_client, importlib.metadata as m, pathlib; "
             "print(m.version('inkmesh-client'), pathlib.Path(inkmesh_client.__file__).parent.joinpath('py.typed').exists())")
    out = subprocess.run([sys.executable, "-c", probe], env={"PYTHONPATH": str(tmp_path / "site")},
                         cwd=tmp_path, check=True, capture_output=True, text=True, timeout=60).stdout
    assert out.split() == ["0.1.0", "True"]

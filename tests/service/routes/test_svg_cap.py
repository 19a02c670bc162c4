"""INKMESH_MAX_SVG_BYTES over a live server: an SVG whose size bound passes it is a 413
naming the setting and what to change; PNG of the same request, and smaller SVGs, still
render."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest
from liveserver import LiveServer, assert_problem, assert_still_serves, base_settings, start_server, stop_server

WIREFRAME = {"lines": {"wireframe": {"enabled": True}}, "output": {"format": "svg", "width": 512, "height": 512}}


@pytest.fixture(scope="module")
def capped(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    live = start_server(base_settings(tmp_path_factory.mktemp("svg-cap"), workers=1, max_svg_bytes=200_000))
    yield live
    stop_server(live)


def test_an_svg_over_the_cap_is_413_naming_the_setting_and_the_remedies(capped: LiveServer, meshes_dir: Path) -> None:
    bunny = (meshes_dir / "stanford-bunny.obj").read_bytes()
    with capped.client() as client:
        mesh_id = client.post("/v1/meshes", files={"mesh": ("bunny.obj", bunny)}).json()["id"]
        r = client.post(f"/v1/meshes/{mesh_id}/render", json=WIREFRAME)
        body = assert_problem(r, 413, "INKMESH_MAX_SVG_BYTES", "200,000", "lines.wireframe", "lines.crease.angle",
                              "output.format png")
        assert body["type"] == "urn:inkmesh:problem:limit-exceeded"
        png = {**WIREFRAME, "output": {**WIREFRAME["output"], "format": "png"}}
        assert client.post(f"/v1/meshes/{mesh_id}/render", json=png).status_code == 200
        small = client.post(f"/v1/meshes/{mesh_id}/render", json={"output": {"format": "svg", "width": 256, "height": 256}})
        assert small.status_code == 200, small.text
        assert len(small.content) < 200_000
        r = client.post("/v1/render", files={"mesh": ("bunny.obj", bunny)}, data={"params": json.dumps(WIREFRAME)})
        assert_problem(r, 413, "INKMESH_MAX_SVG_BYTES")
        assert_still_serves(client)

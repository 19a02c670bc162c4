"""What the schemathesis run found, one regression test per finding (see test_schemathesis.py)."""

from __future__ import annotations

import json
from collections.abc import Iterator

import httpx
import pytest
from liveserver import LiveServer, assert_problem
from meshgen import cube_obj

SMALL = {"width": 48, "height": 48}


@pytest.fixture
def http(contract_server: LiveServer) -> Iterator[httpx.Client]:
    with contract_server.client() as c:
        yield c


def _render(http: httpx.Client, params: dict[str, object]) -> httpx.Response:
    return http.post("/v1/render", files={"mesh": ("cube.obj", cube_obj())},
                     data={"params": json.dumps({"output": SMALL, **params})})


def test_405_allow_names_every_method_of_the_path(http: httpx.Client) -> None:
    r = http.request("PUT", "/v1/meshes/" + "0" * 64)
    assert_problem(r, 405)
    assert r.headers["allow"] == "DELETE, GET"


@pytest.mark.parametrize("camera", [{"eye": [0, 0, 0]}, {"eye": [0.0, 0.0, 0.0], "up": [1, 0, 0]}])
def test_an_eye_at_the_default_target_is_a_422(http: httpx.Client, camera: dict[str, object]) -> None:
    body = assert_problem(_render(http, {"camera": camera}), 422, "camera.eye", "the point looked at")
    assert body["type"] == "urn:inkmesh:problem:invalid-params"
    assert body["errors"] == [{"loc": ["camera"], "msg": body["detail"], "type": "value_error"}]


def test_an_eye_too_far_to_project_is_a_422(http: httpx.Client) -> None:
    assert_problem(_render(http, {"camera": {"eye": [1e300, 1e300, 0.0]}}), 422, "not finite")


def test_a_large_offset_factor_with_wide_lines_renders(http: httpx.Client) -> None:
    """factor × line reach passes the request's bound of 16: a GL value, not a 500."""
    r = _render(http, {"lines": {"offset": {"factor": 16}, "silhouette": {"width": 8}}})
    assert r.status_code == 200, r.text


def test_a_vanishing_fov_is_refused_by_the_schema(http: httpx.Client) -> None:
    assert_problem(_render(http, {"camera": {"fov": 5e-324}}), 422, "camera.fov")
    assert _render(http, {"camera": {"fov": 0.01}}).status_code == 200


def test_fields_of_another_variant_without_its_tag_are_refused(http: httpx.Client) -> None:
    """No ``method``: the object-space silhouette, which has no normal_threshold (the
    schema says so too: image_space requires its tag)."""
    assert_problem(_render(http, {"lines": {"silhouette": {"normal_threshold": 40}}}), 422, "normal_threshold")
    assert _render(http, {"lines": {"silhouette": {"method": "image_space", "normal_threshold": 40}}}).status_code == 200

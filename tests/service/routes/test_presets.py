"""/v1/presets: every preset as a full RenderRequest."""

from __future__ import annotations

import httpx
from liveserver import assert_problem

from api_schemas.presets import PRESETS
from api_schemas.request import RenderRequest, preset_request


def test_the_list_has_every_preset_as_a_full_request(client: httpx.Client) -> None:
    body = client.get("/v1/presets").json()
    assert list(body) == list(PRESETS)
    for name, request in body.items():
        assert RenderRequest.model_validate(request) == preset_request(name)
        assert set(request) >= {"output", "camera", "light", "fill", "lines"}


def test_one_preset_by_name(client: httpx.Client) -> None:
    r = client.get("/v1/presets/halo")
    assert r.status_code == 200
    assert RenderRequest.model_validate(r.json()) == preset_request("halo")


def test_an_unknown_preset_is_404_listing_the_names(client: httpx.Client) -> None:
    assert_problem(client.get("/v1/presets/watercolor"), 404, "watercolor", "toon", "hidden_line")

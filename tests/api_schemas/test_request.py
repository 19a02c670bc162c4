"""RenderRequest: defaults, presets (deep merge), strictness, messages naming the field."""

from __future__ import annotations

from typing import Any

import pytest
from pydantic import ValidationError

from api_schemas.presets import PRESETS, deep_merge
from api_schemas.request import RenderRequest, preset_request


def _error_locs(params: dict[str, Any]) -> list[str]:
    with pytest.raises(ValidationError) as info:
        RenderRequest.model_validate(params)
    return [".".join(str(p) for p in e["loc"]) for e in info.value.errors()]


def test_defaults_are_a_three_quarter_toon_render() -> None:
    r = RenderRequest()
    assert r.fill.mode == "toon" and r.lines.silhouette.method == "object_space"
    assert r.lines.crease.angle == 60.0 and 0 < r.camera.azimuth < 90 and 0 < r.camera.elevation < 45


@pytest.mark.parametrize(("params", "loc"), [
    ({"output": {"width": 0}}, "output.width"),
    ({"output": {"width": 5000}}, "output.width"),
    ({"output": {"background": "red"}}, "output.background"),
    ({"output": {"antialias": 3}}, "output.antialias"),
    ({"camera": {"fov": 0}}, "camera.fov"),
    ({"camera": {"azimuth": False}}, "camera.azimuth"),
    ({"camera": {"eye": [1, 2]}}, "camera.eye"),
    ({"lines": {"crease": {"angle": 200}}}, "lines.crease.angle"),
    ({"lines": {"silhouette": {"method": "nope"}}}, "lines.silhouette"),
    ({"fill": {"mode": "toon", "tones": ["#000000"]}}, "fill.toon.tones"),
    ({"fill": {"mode": "lambert", "tones": 3}}, "fill.lambert.tones"),
    ({"colour": 1}, "colour"),
    ({"preset": "nope"}, "preset"),
])
def test_invalid_values_name_the_field(params: dict[str, Any], loc: str) -> None:
    assert any(l.startswith(loc) for l in _error_locs(params)), _error_locs(params)


def test_strict_types_reject_lax_coercions() -> None:
    for bad in ({"output": {"width": "800"}}, {"output": {"width": 800.0}},
                {"lines": {"crease": {"enabled": 1}}}, {"light": {"direction": [0, 0, "1"]}}):
        with pytest.raises(ValidationError):
            RenderRequest.model_validate(bad)


def test_explicit_eye_turns_auto_fit_off_and_rejects_orbit_fields() -> None:
    assert RenderRequest.model_validate({"camera": {"eye": [0, 0, 5]}}).camera.eye == [0, 0, 5]
    assert "camera" in _error_locs({"camera": {"eye": [0, 0, 5], "azimuth": 10}})[0]
    assert "camera" in _error_locs({"camera": {"target": [0, 0, 0]}})[0]


def test_preset_fields_sit_under_the_callers() -> None:
    r = RenderRequest.model_validate({"preset": "technical", "output": {"width": 512},
                                      "lines": {"crease": {"width": 4.0}}})
    assert r.fill.mode == "gooch" and r.output.width == 512
    assert r.lines.crease.width == 4.0 and r.lines.crease.angle == 35.0  # the preset's angle stays


def test_changing_a_union_tag_replaces_the_subtree() -> None:
    r = RenderRequest.model_validate({"preset": "technical", "fill": {"mode": "flat", "color": "#ff0000"}})
    assert r.fill.mode == "flat"
    assert deep_merge({"fill": {"mode": "gooch", "cool": "#000"}}, {"fill": {"mode": "flat"}}) == {"fill": {"mode": "flat"}}
    # Not a union: wireframe.method changes without dropping the preset's enabled flag.
    assert RenderRequest.model_validate({"preset": "wireframe", "lines": {"wireframe": {"method": "texture"}}}).lines.wireframe.enabled


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_every_preset_round_trips_as_a_full_request(name: str) -> None:
    full = preset_request(name)
    assert RenderRequest.model_validate(full.model_dump(mode="json")) == full

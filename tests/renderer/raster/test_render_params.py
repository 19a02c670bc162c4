"""Every parameter the schema accepts changes the output (no silently ignored fields)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from api_schemas.presets import deep_merge

SMALL = {"output": {"width": 96, "height": 96, "antialias": 1}}
BUNNY = "stanford-bunny.obj"
FANDISK = "fandisk.obj"


def _nest(path: str, value: Any) -> dict[str, Any]:
    out: dict[str, Any] = value
    for key in reversed(path.split(".")):
        out = {key: out}
    return out


# (mesh, base request, field path, new value). Base requests set the mode whose field varies.
TOON = {"fill": {"mode": "toon"}}
LAMBERT = {"fill": {"mode": "lambert"}}
GOOCH = {"fill": {"mode": "gooch"}}
FLAT = {"fill": {"mode": "flat"}}
LOW_BOUNDARY_VIEW = {"camera": {"elevation": -60.0}}
WIRE = {"lines": {"wireframe": {"enabled": True}}}
HIDDEN = {"lines": {"hidden": {"mode": "dashed"}}}
SHOW = {"fill": {"mode": "none"}, "lines": {"hidden": {"mode": "show", "color": "#000000"}}}
CASES: list[tuple[str, dict[str, Any], str, Any]] = [
    (BUNNY, {}, "preset", "technical"),
    (BUNNY, {}, "output.width", 80),
    (BUNNY, {}, "output.height", 80),
    (BUNNY, {}, "output.background", "#336699"),
    (BUNNY, {}, "output.background", "transparent"),
    (BUNNY, {}, "output.antialias", 4),
    (BUNNY, {}, "output.antialias", 2),
    (BUNNY, {}, "camera.azimuth", 120.0),
    (BUNNY, {}, "camera.elevation", -40.0),
    (BUNNY, {}, "camera.projection", "orthographic"),
    (BUNNY, {}, "camera.fov", 70.0),
    (BUNNY, {}, "camera.margin", 2.0),
    (BUNNY, {}, "camera.eye", [0.3, 0.2, 0.4]),
    (BUNNY, {"camera": {"eye": [0.3, 0.2, 0.4]}}, "camera.target", [0.0, 0.1, 0.0]),
    (BUNNY, {"camera": {"eye": [0.3, 0.2, 0.4]}}, "camera.up", [1.0, 0.0, 0.0]),
    (BUNNY, {}, "light.direction", [1.0, 0.0, 0.2]),
    (BUNNY, {"light": {"direction": [0.0, 1.0, 0.0]}}, "light.space", "world"),
    (BUNNY, {}, "fill.mode", "gooch"),
    (BUNNY, FLAT, "fill.color", "#ff0000"),
    (BUNNY, LAMBERT, "fill.color", "#ff0000"),
    (BUNNY, LAMBERT, "fill.ambient", 0.6),
    (BUNNY, TOON, "fill.tones", ["#000000", "#ffffff"]),
    (BUNNY, TOON, "fill.tones.count", 5),
    (BUNNY, TOON, "fill.tones.color", "#00ff00"),
    (BUNNY, TOON, "fill.tones.dark", 0.8),
    (BUNNY, TOON, "fill.ramp_filter", "linear"),
    (BUNNY, TOON, "fill.specular.enabled", False),
    (BUNNY, TOON, "fill.specular.threshold", 0.8),
    (BUNNY, TOON, "fill.specular.color", "#ff0000"),
    (BUNNY, GOOCH, "fill.color", "#ff0000"),
    (BUNNY, GOOCH, "fill.cool", "#00ff00"),
    (BUNNY, GOOCH, "fill.warm", "#ff00ff"),
    (BUNNY, GOOCH, "fill.alpha", 0.9),
    (BUNNY, GOOCH, "fill.beta", 0.0),
    (BUNNY, {}, "lines.silhouette.enabled", False),
    (BUNNY, {}, "lines.silhouette.width", 6.0),
    (BUNNY, {}, "lines.silhouette.color", "#ff0000"),
    (FANDISK, {}, "lines.crease.enabled", False),
    (FANDISK, {}, "lines.crease.angle", 100.0),
    (FANDISK, {}, "lines.crease.width", 5.0),
    (FANDISK, {}, "lines.crease.color", "#ff0000"),
    (BUNNY, LOW_BOUNDARY_VIEW, "lines.boundary.enabled", False),
    (BUNNY, LOW_BOUNDARY_VIEW, "lines.boundary.width", 5.0),
    (BUNNY, LOW_BOUNDARY_VIEW, "lines.boundary.color", "#ff0000"),
    (FANDISK, {}, "lines.wireframe.enabled", True),
    (FANDISK, WIRE, "lines.wireframe.method", "stencil"),
    (FANDISK, WIRE, "lines.wireframe.method", "texture"),
    (FANDISK, WIRE, "lines.wireframe.width", 3.0),
    (FANDISK, WIRE, "lines.wireframe.color", "#ff0000"),
    (FANDISK, WIRE, "lines.offset.factor", 0.0),
    (FANDISK, {**WIRE, "lines": {**WIRE["lines"], "offset": {"factor": 0.0}}}, "lines.offset.units", 4000.0),
    (FANDISK, {}, "lines.hidden.mode", "dashed"),
    (FANDISK, {}, "lines.hidden.mode", "faint"),
    (FANDISK, {}, "lines.hidden.mode", "show"),
    (FANDISK, HIDDEN, "lines.hidden.color", "#ff0000"),
    (FANDISK, HIDDEN, "lines.hidden.width", 3.0),
    (FANDISK, HIDDEN, "lines.hidden.dash", 2.0),
    (FANDISK, SHOW, "lines.halo.width", 3.0),
    (FANDISK, {**SHOW, "lines": {**SHOW["lines"], "halo": {"width": 3.0}}}, "lines.halo.shorten", False),
]


def _id(case: tuple[str, dict[str, Any], str, Any]) -> str:
    return f"{case[2]}={case[3]}"


@pytest.mark.parametrize("case", CASES, ids=[_id(c) for c in CASES])
def test_parameter_changes_the_output(scene, case) -> None:  # type: ignore[no-untyped-def]
    mesh, base, path, value = case
    s = scene(mesh)
    request = deep_merge(SMALL, base)
    before, _ = s.render(request)
    after, _ = s.render(deep_merge(request, _nest(path, value)))
    assert before.shape != after.shape or not np.array_equal(before, after), f"{path} changed nothing"

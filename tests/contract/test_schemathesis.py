"""Contract fuzzing: schemathesis against the live server, from the committed openapi.json.

Deterministic (fixed seed, ``deterministic = true``, no example database) and bounded
(``max-examples``): ``schemathesis.toml`` beside this file lists the checks, and the checks
left out with their reasons. Schema-valid ("positive") cases are made *renderable* before
they are sent (:func:`prepare`), so that they exercise real renders rather than stop at the
mesh parser; each adjustment states the rule JSON Schema cannot express that it stands for.

Findings, each fixed and kept by a test in ``test_contract_findings.py``:

- a fill offset factor near its bound with wide lines: 500 (the renderer re-validated a GL
  value against the request's bound) - fixed in ``renderer/plan.py``;
- ``camera.eye`` at the point looked at, or so far out the matrices overflow: 500 (NaN
  matrices) - now ``CameraError``, a 422;
- a positive ``camera.fov`` so small it rounds to 0: 500 - the schema now says ``>= 0.01``;
- ``Allow`` on a 405 named only the first route of a path - now every documented method;
- ``{"silhouette": {"normal_threshold": 40}}`` was a valid image-space silhouette to the
  schema but an object-space one (422) to the server - the schema now requires the tag on
  every variant but the default.
"""

from __future__ import annotations

import copy
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from hypothesis.stateful import run_state_machine_as_test
from liveserver import LiveServer, base_settings, start_server, stop_server
from meshgen import cube_obj
from schemathesis import Case
from schemathesis.config import SchemathesisConfig

from renderer.mesh import content_hash

HERE = Path(__file__).resolve().parent
CONFIG = SchemathesisConfig.from_path(HERE / "schemathesis.toml")
schema = schemathesis.openapi.from_path(HERE.parents[1] / "openapi.json", config=CONFIG)

CUBE = cube_obj()
CUBE_ID = content_hash(CUBE, "obj")
CUBE_CENTER = [0.0, 0.0, 0.0]
MAX_SIDE = 64  # fuzzed renders at most 64 x 64 px: cheap on llvmpipe
FAR = 1e6  # camera coordinates beyond this overflow the matrices: a 422, tested on its own


def _camera(camera: dict[str, Any]) -> None:
    """Drop what breaks camera's rules that JSON Schema cannot state: target and up need an
    eye; an eye excludes the orbit fields; up != 0; the eye is not the point looked at (the
    cube's center by default) and not so far out that the matrices overflow (CameraError)."""
    if camera.get("eye") is None:
        camera.pop("target", None)
        camera.pop("up", None)
        return
    for orbit in ("azimuth", "elevation", "margin"):
        camera.pop(orbit, None)
    for name in ("eye", "target", "up"):
        if isinstance(camera.get(name), list):
            camera[name] = [max(-FAR, min(FAR, c)) for c in camera[name]]
    if camera["eye"] == (camera.get("target") or CUBE_CENTER):
        camera["eye"] = [c + 5.0 for c in camera["eye"]]
    if camera.get("up") is not None and not any(camera["up"]):
        camera.pop("up")


def _explicit_tags(params: dict[str, Any]) -> None:
    """Name the union tags the schema implies. To the schema a fill without ``mode`` is a
    toon fill (a silhouette without ``method`` an object-space one); the server reads it as
    the *preset's* fill (``{"preset": "flat", "fill": {"color": ...}}`` is a flat fill). JSON
    Schema cannot make that depend on ``preset``, so with a preset the tag is made explicit."""
    fill = params.get("fill")
    if isinstance(fill, dict) and "mode" not in fill:
        fill["mode"] = "toon"
    lines = params.get("lines")
    silhouette = lines.get("silhouette") if isinstance(lines, dict) else None
    if isinstance(silhouette, dict) and "method" not in silhouette:
        silhouette["method"] = "object_space"


def _integers(params: dict[str, Any]) -> None:
    """JSON Schema counts ``28.0`` as an integer; the strict models do not (no lax number
    coercion, as ``false`` is no number): integral floats in integer fields become ints."""
    output = params.get("output")
    fill = params.get("fill")
    tones = fill.get("tones") if isinstance(fill, dict) else None
    for parent, key in ((output, "width"), (output, "height"), (output, "antialias"), (tones, "count")):
        if isinstance(parent, dict) and isinstance(parent.get(key), float):
            parent[key] = int(parent[key])


_LAYOUT_OPTIONS = ("columns", "gap", "labels", "fps", "loop", "iso", "title_block")


def _views(params: dict[str, Any]) -> None:
    """The rules of several views JSON Schema cannot state: one of ``views``, ``turntable``
    and ``output.projection_method``, no ``camera`` beside it, distinct view names, a layout
    that fits the format, only that layout's options (at most 3 views: cheap renders)."""
    output = params["output"]
    drawing = params.get("preset") == "three_view"  # the preset's projection_method gives the views
    if drawing:
        params.pop("views", None)
        params.pop("turntable", None)
        output.pop("projection_method", None)
    if isinstance(params.get("views"), list):
        params.pop("turntable", None)
        output.pop("projection_method", None)
        params["views"] = params["views"][:3]
        for i, view in enumerate(params["views"]):
            if isinstance(view, dict):
                _camera(view)
                if "name" in view:
                    view["name"] = f"v{i}"
    elif isinstance(params.get("turntable"), dict):
        output.pop("projection_method", None)
        params["turntable"]["frames"] = min(int(params["turntable"].get("frames", 3)), 3)
    sources = [params.get("views"), params.get("turntable"), output.get("projection_method")]
    if not drawing and not any(s is not None for s in sources):
        for key in ("layout", *_LAYOUT_OPTIONS):
            output.pop(key, None)
        if output.get("format") in ("webp", "apng"):
            output["format"] = "png"
        return
    params.pop("camera", None)
    if output.get("format") in ("webp", "apng"):
        output["layout"] = "animation"
    elif output.get("layout") not in ("sheet", "sprite") or (output["layout"] == "sprite" and output.get("format") == "svg"):
        output["layout"] = "sheet"
    keep = {"animation": ("fps", "loop"), "sheet": ("columns", "gap", "labels", "iso", "title_block"),
            "sprite": ("columns", "gap")}
    for key in _LAYOUT_OPTIONS:
        if key not in keep[output["layout"]]:
            output.pop(key, None)
    if output.get("projection_method") is None and not drawing:
        output.pop("iso", None)
        output.pop("title_block", None)


def _hatch(params: dict[str, Any]) -> None:
    """A hatch fill's rules JSON Schema cannot state: one spacing and angle per band,
    cross_from at most bands, a spacing wider than the line, and no object-space lines as a
    vector SVG fill."""
    fill = params.get("fill")
    if not isinstance(fill, dict) or fill.get("mode") != "hatch":
        return
    bands = int(fill.get("bands", 4))
    for name in ("spacing", "angles"):
        if isinstance(fill.get(name), list):
            values = fill[name][:bands]
            fill[name] = values + [values[-1]] * (bands - len(values))
    fill["cross_from"] = min(int(fill.get("cross_from", 2)), bands)
    width = float(fill.get("width", 1.0))
    if isinstance(fill.get("spacing"), list):
        fill["spacing"] = [s if s == 0 or s > width else 0 for s in fill["spacing"]]
    output = params["output"]
    if fill.get("space") == "object" and output.get("format") == "svg" and output.get("svg_fill") == "vector":
        fill["space"] = "screen"


def _plotter(params: dict[str, Any]) -> None:
    """Paper and pen order are SVG's: dropped from other formats; a margin needs a page and
    must leave some of it."""
    output = params["output"]
    if params.get("preset") == "plotter":  # its paper is an SVG's
        output["format"] = "svg"
    if output.get("format") != "svg":
        for key in ("units", "page", "margin", "pen_order"):
            output.pop(key, None)
    has_page = output["page"] is not None if "page" in output else params.get("preset") == "plotter"
    if not has_page:
        output["margin"] = 0.0
    elif output.get("margin"):
        output["margin"] = 1.0


LINE_TYPES = ("silhouette", "crease", "boundary", "material_boundary", "intersection", "light_contour", "wireframe")
STYLED_PRESETS = ("ink", "sketch")  # presets whose lines carry stroke styles
LEVEL_PRESETS = ("blueprint",)  # presets that set hidden.levels / style_by_level


def _lines(params: dict[str, Any]) -> None:
    """The line rules JSON Schema cannot state: ``hidden.levels``/``style_by_level`` need a
    drawn hidden mode and no more styles than levels; stroke styles need edge silhouettes, the
    polygon-offset wireframe and no halo (also when a preset brings the styles or levels)."""
    lines = params.get("lines")
    if not isinstance(lines, dict):
        return
    preset = params.get("preset")
    hidden = lines.get("hidden")
    if isinstance(hidden, dict):
        levels, styles = hidden.get("levels"), hidden.get("style_by_level")
        if isinstance(levels, float):
            hidden["levels"] = levels = int(levels)
        preset_levels = preset in LEVEL_PRESETS and ("levels" not in hidden or "style_by_level" not in hidden)
        if (levels is not None or styles is not None or preset_levels) and hidden.get("mode") not in ("dashed", "faint"):
            hidden["mode"] = "dashed"  # (absent: the default "off", or the preset's)
        if isinstance(levels, int) and isinstance(styles, list) and len(styles) > levels:
            hidden["style_by_level"] = styles[:levels]
        if preset in LEVEL_PRESETS and isinstance(levels, int) and "style_by_level" not in hidden:
            hidden["style_by_level"] = None
    styled = preset in STYLED_PRESETS
    for name in LINE_TYPES:
        style = lines.get(name)
        stroke = style.get("stroke") if isinstance(style, dict) else None
        if isinstance(stroke, dict):
            sketch = stroke.get("sketch")
            if isinstance(sketch, dict):
                for key in ("passes", "seed"):
                    if isinstance(sketch.get(key), float):
                        sketch[key] = int(sketch[key])
            if name == "silhouette" and style.get("method", "object_space") not in ("object_space", "smooth"):
                style["stroke"] = None
            elif name == "wireframe" and style.get("method", "polygon_offset") != "polygon_offset":
                style["stroke"] = None
            else:
                styled = True
    halo = lines.get("halo")
    if styled and isinstance(halo, dict) and halo.get("width"):
        halo["width"] = 0.0


def renderable(params: Any) -> Any:
    """A schema-valid RenderRequest the server must render: output capped at MAX_SIDE, and
    the two rules the schema cannot express (camera, non-zero light) respected."""
    if params is None:
        params = {}
    if not isinstance(params, dict):
        return params
    params = copy.deepcopy(params)
    output = params.setdefault("output", {})
    if isinstance(output, dict):
        for side in ("width", "height"):
            output[side] = int(min(output.get(side, MAX_SIDE), MAX_SIDE))
    if isinstance(params.get("camera"), dict):
        _camera(params["camera"])
    if isinstance(output, dict):
        if params.get("preset") == "plotter":  # its paper is an SVG's: known before the layout is picked
            output["format"] = "svg"
        _views(params)
        _hatch(params)
        _plotter(params)
    if params.get("preset") is not None:
        _explicit_tags(params)
    _integers(params)
    _lines(params)
    light = params.get("light")
    if isinstance(light, dict) and isinstance(light.get("direction"), list) and not any(light["direction"]):
        light.pop("direction")
    return params


def prepare(case: Case) -> None:
    """Positive cases get a real mesh (the multipart ``mesh`` part, or the stored cube's id)
    and renderable params. Negative cases go out as generated."""
    if case.meta is None or not case.meta.generation.mode.is_positive:
        return
    op = case.operation.definition.raw.get("operationId")
    if op in ("render", "upload_mesh") and isinstance(case.body, dict):
        case.body = {**case.body, "mesh": CUBE.decode(), "format": "obj"}  # str: a JSON string, as the schema says
        if op == "render":
            case.body["params"] = renderable(case.body.get("params"))
    if op == "render_mesh":
        case.path_parameters = {**(case.path_parameters or {}), "mesh_id": CUBE_ID}
        case.body = renderable(case.body)


@pytest.fixture(scope="module")
def stored_cube(contract_server: LiveServer) -> str:
    r = httpx.post(contract_server.url + "/v1/meshes", files={"mesh": ("cube.obj", CUBE)}, timeout=60)
    assert r.status_code in (200, 201), r.text
    assert r.json()["id"] == CUBE_ID
    return CUBE_ID


@schema.parametrize()
def test_api_conforms_to_openapi(case: Case, contract_server: LiveServer, stored_cube: str) -> None:
    prepare(case)
    case.call_and_validate(base_url=contract_server.url)


@pytest.fixture
def fresh_server(tmp_path: Path) -> Iterator[LiveServer]:
    """A server of its own with an empty store: the scenarios depend on what is stored."""
    live = start_server(base_settings(tmp_path / "store", workers=1, fault_injection=False,
                                      max_width=256, max_height=256))
    yield live
    stop_server(live)


def test_stateful_links_hold(fresh_server: LiveServer) -> None:
    """Upload -> get / render / delete along the OpenAPI links of ``POST /v1/meshes``: the
    stateful checks (an uploaded mesh is there; a deleted one is gone) and all the others."""
    url = fresh_server.url

    class Workflow(schema.as_state_machine()):  # type: ignore[misc]
        def before_call(self, case: Case) -> None:
            prepare(case)

        def get_call_kwargs(self, case: Case) -> dict[str, Any]:
            return {"base_url": url}

        def teardown(self) -> None:
            # every scenario starts from the empty store (hypothesis replays scenarios and
            # needs them to see the same responses); positive uploads are all the cube
            httpx.delete(f"{url}/v1/meshes/{CUBE_ID}", timeout=60)
            super().teardown()

    run_state_machine_as_test(Workflow, settings=settings(
        max_examples=15, stateful_step_count=6, derandomize=True, database=None, deadline=None,
        suppress_health_check=list(HealthCheck)))

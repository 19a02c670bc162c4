"""The web front end in a real browser (Debian's Chromium, driven by playwright-core)
against the real service: upload, render, re-render on change, errors, downloads, copies,
the comparison, and screenshots at 1280×800 and 390×844 (kept in the test's temp dir)."""

from __future__ import annotations

import json
import subprocess
import typing
from pathlib import Path
from typing import Any

import PIL.Image
import pytest
import trimesh
from api_schemas.request import RenderRequest
from assetgen import QUAD_UV, checker, quad, textured
from pydantic import BaseModel
from trimesh.visual.material import PBRMaterial
from webtools import WebServer

SCENARIO = Path(__file__).with_name("ui_scenario.mjs")


def checker_quad_glb() -> bytes:
    """A quad textured with a 2 x 2 checker of green (0, 200, 80) and magenta (200, 0, 200):
    colors the front end's default orange never shows (as TEXTURE_COLORS in ui_scenario.mjs)."""
    pixels = checker(8, 2, (0, 200, 80, 255), (200, 0, 200, 255))
    material = PBRMaterial(name="checker", baseColorTexture=PIL.Image.fromarray(pixels, "RGBA"))
    return bytes(trimesh.Scene(textured(quad(), QUAD_UV, material)).export(file_type="glb"))
TIMEOUT_S = 420


@pytest.fixture(scope="module")
def seen(web_server: WebServer, meshes_dir: Path, node: str, chromium: Path,
         tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """What the browser saw, step by step (ui_scenario.mjs), and where its screenshots are."""
    out = tmp_path_factory.mktemp("web-ui")
    asset = out / "checker-quad.glb"
    asset.write_bytes(checker_quad_glb())
    proc = subprocess.run([node, str(SCENARIO), web_server.url, str(meshes_dir / "fandisk.obj"),
                           str(chromium), str(out), str(asset)], capture_output=True, text=True, timeout=TIMEOUT_S)
    results_file = out / "results.json"
    if not results_file.is_file():
        pytest.fail(f"ui_scenario.mjs wrote no results (exit {proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    results: dict[str, Any] = json.loads(results_file.read_text())
    results["out"] = out
    print(f"web UI screenshots in {out}")
    return results


def step(seen: dict[str, Any], name: str) -> Any:
    if name not in seen:
        failed = seen.get("failed", {})
        pytest.fail(f"the browser never finished step {name!r}; it failed at {failed.get('step')!r}:\n"
                    f"{failed.get('error')}\n(screenshot in {seen['out']})")
    return seen[name]


def test_the_page_loads_with_presets_samples_and_a_label_on_every_control(seen: dict[str, Any]) -> None:
    loaded = step(seen, "loaded")
    assert "inkmesh" in loaded["title"]
    assert {"toon", "hidden_line", "technical"} <= set(loaded["presets"])
    assert "fandisk.obj" in loaded["samples"]
    assert loaded["unlabelled"] == []
    assert loaded["duplicate_ids"] == []


def test_an_uploaded_mesh_is_rendered_and_the_gl_renderer_shown(seen: dict[str, Any]) -> None:
    first = step(seen, "first_render")
    assert first["image"]["type"] == "image/png"
    assert (first["image"]["width"], first["image"]["height"]) == (800, 800)
    assert first["timing"].startswith("Rendered in ")
    assert "GL renderer:" in first["renderer"] and first["renderer"].strip() != "· GL renderer: unknown"
    assert "fandisk.obj" in first["mesh_info"] and "faces" in first["mesh_info"]


def test_changing_the_crease_angle_renders_a_different_image(seen: dict[str, Any]) -> None:
    crease = step(seen, "crease")
    assert crease["before"] != crease["after"]
    assert crease["label"] == "20°"
    assert crease["request"]["lines"]["crease"]["angle"] == 20


def test_a_stroke_style_is_sent_and_switched_off_again(seen: dict[str, Any]) -> None:
    stroke = step(seen, "stroke")
    assert stroke["before"] != stroke["after"]
    sent = stroke["request"]["lines"]["silhouette"]["stroke"]
    assert sent["taper"]["start"] == 30 and sent["dash"] == [8, 8]
    assert "stroke" not in stroke["off"]["lines"].get("silhouette", {})


def test_the_camera_orbits_with_the_arrow_keys_and_by_dragging(seen: dict[str, Any]) -> None:
    assert step(seen, "keyboard_orbit")["azimuth"] == "40"
    dragged = step(seen, "drag_orbit")
    assert dragged["azimuth"] == "60" and dragged["elevation"] == "30"


def test_a_change_aborts_the_render_in_flight(seen: dict[str, Any]) -> None:
    aborted = step(seen, "abort")
    assert aborted["failed"] == ["net::ERR_ABORTED"], aborted
    assert aborted["renders"] == 1 and aborted["halo"] == "0"


def test_a_422_is_shown_in_plain_words_beside_the_control_and_cleared(seen: dict[str, Any]) -> None:
    error = step(seen, "field_error")
    assert error["text"].startswith("Width must be at most 2048"), error["text"]
    assert error["invalid"] == "true" and error["cleared"] is True


def test_svg_output_is_shown_and_downloaded_as_svg(seen: dict[str, Any]) -> None:
    svg = step(seen, "svg")
    assert svg["shown"] == "image/svg+xml"
    assert svg["download"]["name"] == "fandisk.svg"
    assert "<svg" in svg["download"]["head"] or svg["download"]["head"].startswith("<?xml")
    png = step(seen, "png_download")
    assert png["name"] == "fandisk.png" and png["head"].startswith("\x89PNG")


def test_copy_as_json_and_curl_give_the_current_request(seen: dict[str, Any]) -> None:
    request = step(seen, "copy_json")
    assert request["preset"] == "toon"
    assert request["lines"]["crease"]["angle"] == 20 and request["output"]["format"] == "svg"
    curl = step(seen, "copy_curl")
    assert "-F mesh=@'fandisk.obj'" in curl and "/v1/meshes/" in curl and "/render -o 'fandisk.svg'" in curl


def test_the_comparison_renders_every_silhouette_method_labelled(seen: dict[str, Any]) -> None:
    figures = step(seen, "compare")
    assert len(figures) == 6 and all(f["loaded"] for f in figures)
    captions = " ".join(f["caption"] for f in figures)
    for label in ("object space", "smooth", "texture", "back faces", "inverted hull", "image space"):
        assert label in captions


def test_the_comparison_renders_every_wireframe_method_labelled(seen: dict[str, Any]) -> None:
    figures = step(seen, "compare_wireframe")
    assert [f["caption"].split(" · ")[0] for f in figures] == ["polygon offset", "stencil (exact)", "line texture"]
    assert all(f["loaded"] for f in figures)


def test_the_object_space_vs_smooth_comparison_renders_both(seen: dict[str, Any]) -> None:
    figures = step(seen, "compare_smooth")
    assert [f["caption"].split(" · ")[0] for f in figures] == ["object space (edges)", "smooth (interpolated n·v)"]
    assert all(f["loaded"] for f in figures)


def test_a_bad_upload_shows_the_services_reason_and_keeps_the_last_mesh(seen: dict[str, Any]) -> None:
    bad = step(seen, "bad_upload")
    assert bad["text"].startswith("broken.obj: This file is not a mesh the service can use"), bad["text"]
    assert bad["text"].endswith("Still showing fandisk.obj."), bad["text"]


def test_a_sample_mesh_from_the_service_can_be_chosen(seen: dict[str, Any]) -> None:
    sample = step(seen, "sample")
    assert sample["mesh_info"].startswith("spot.obj: ") and sample["error_hidden"] is True


def test_a_turntable_job_shows_its_progress_then_plays_as_an_animated_webp(seen: dict[str, Any]) -> None:
    spin = step(seen, "views_turntable")
    assert spin["error"] == "" and spin["picture"]["type"] == "image/webp", spin
    assert (spin["picture"]["width"], spin["picture"]["height"]) == (320, 320)
    counts = [int(t.split(" of ")[0]) for t in spin["seen"] if " of 36 views" in t]
    assert counts and counts == sorted(counts) and counts[-1] == 36, spin["seen"]


def test_the_three_view_tab_shows_the_drawing_and_the_sheet_downloads(seen: dict[str, Any]) -> None:
    three = step(seen, "views_three")
    assert three["error"] == "" and three["picture"]["type"] == "image/svg+xml", three
    assert three["picture"]["kind"] == "three_view" and three["picture"]["width"] == 640
    sheet = step(seen, "views_sheet")
    assert sheet["name"] == "spot-sheet.png" and sheet["head"].startswith("\x89PNG")


def test_the_narrow_layout_has_no_horizontal_scroll_and_nothing_logged(seen: dict[str, Any]) -> None:
    narrow = step(seen, "narrow")
    assert narrow["scrollWidth"] <= narrow["innerWidth"]
    for name in ("wide-1280x800.png", "compare-silhouettes-1280x800.png", "narrow-390x844.png"):
        assert (seen["out"] / name).stat().st_size > 10_000
    assert seen["console_errors"] == []


def test_an_uploaded_textured_model_shows_its_texture_and_the_colors_control_switches_it_off(
        seen: dict[str, Any]) -> None:
    asset = step(seen, "asset_colors")
    assert "1 material: checker (#ffffff, textured)" in asset["mesh_info"]
    assert asset["colors"] == "auto"
    green, magenta = asset["near"]
    assert green > 500 and magenta > 500, asset["near"]  # both cells of the texture on screen
    assert asset["uniform_near"] == [0, 0]  # "uniform": the fill color instead


def test_the_plotter_preview_draws_the_page_and_shows_the_pen_up_travel(seen: dict[str, Any]) -> None:
    plotter = step(seen, "plotter")
    optimized = plotter["optimized"]
    assert optimized["image"]["type"] == "image/svg+xml" and optimized["paper"]
    assert optimized["request"] == {"preset": "plotter"}
    controls = dict(plotter["controls"])
    assert controls == {"hatch-space": "screen", "hatch-bands": "4", "page": "A4", "units": "mm", "margin": "15",
                        "pen-order": "none"}

    def travel(text: str) -> float:
        assert text.startswith("· pen-up travel ") and " mm over " in text, text
        return float(text.split()[3])

    assert 0 < travel(optimized["travel"]) < travel(plotter["none"])


def test_every_line_type_has_its_own_stroke_controls_and_a_preset_style_can_be_dropped(seen: dict[str, Any]) -> None:
    strokes = step(seen, "stroke_types")
    applied = strokes["applied"]
    assert applied["request"] == {"preset": "ink"}  # the controls show the preset exactly
    assert applied["types"] == ["silhouette", "crease", "boundary", "material_boundary", "intersection",
                                "light_contour", "wireframe"]
    assert applied["flags"] == [True, True, True, False]  # ink styles silhouettes, creases, boundaries
    assert strokes["tab"] == {"boundary": True, "silhouette": False}
    assert strokes["dropped"]["lines"]["boundary"]["stroke"] is None
    styled = strokes["styled"]["lines"]["light_contour"]
    assert styled["enabled"] is True and styled["stroke"]["dash"] == [5, 5]
    assert strokes["before"] != strokes["after"]


def test_hidden_lines_get_a_style_per_occlusion_level(seen: dict[str, Any]) -> None:
    levels = step(seen, "level_styles")
    assert levels["applied"]["styles"] == "2" and levels["applied"]["color2"] == "#8fb2e8"
    assert levels["applied"]["request"] == {"preset": "blueprint"}
    sent = levels["widened"]["request"]["lines"]["hidden"]["style_by_level"]
    assert [s["width"] for s in sent] == [3, 1] and [s["dash"] for s in sent] == [6, 3]
    assert levels["widened"]["image"] != levels["before"]
    hidden = levels["off"]["lines"]["hidden"]
    assert hidden == {"mode": "off", "levels": None, "style_by_level": None}  # rendered, not refused
    assert levels["hidden"] is True


def test_each_hatch_band_gets_its_spacing_and_angle(seen: dict[str, Any]) -> None:
    bands = step(seen, "hatch_bands")
    # the service's defaults for 4 bands of width 1: 4 x 1.5^k, the lightest blank; band 5 hidden
    assert bands["defaults"] == [["4", True], ["6", True], ["9", True], ["0", True], ["20.25", False]]
    fill = bands["request"]["fill"]
    assert fill["spacing"] == [3, 6, 9, 0] and fill["angles"] == [45, -30, 45, 45]
    assert bands["before"] != bands["after"]


def test_every_preset_applied_to_the_controls_sends_back_exactly_the_preset(seen: dict[str, Any]) -> None:
    presets = step(seen, "presets_shown_exactly")
    assert list(presets) == step(seen, "loaded")["presets"]
    for name, shown in presets.items():
        assert shown["request"] == {"preset": name}, (name, shown["request"])
        assert shown["status"] == "done", name


def _leaf_paths(model: type[BaseModel], prefix: str = "") -> set[str]:
    """Every scalar field of a request model, dotted; a list of models (style_by_level) by
    its items' fields, unions by every member's fields."""
    paths: set[str] = set()
    for name, field in model.model_fields.items():
        members = _models(field.annotation)
        if members:
            for member in members:
                paths |= _leaf_paths(member, f"{prefix}{name}.")
        else:
            paths.add(prefix + name)
    return paths


def _models(tp: Any) -> list[type[BaseModel]]:
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return [tp]
    return [m for arg in typing.get_args(tp) for m in _models(arg)]


# The page's own controls that stand for request fields they assemble (lists of styles)
_ASSEMBLED = {"ui.level1.mode": "lines.hidden.style_by_level.mode", "ui.level1.color": "lines.hidden.style_by_level.color",
              "ui.level1.width": "lines.hidden.style_by_level.width", "ui.level1.dash": "lines.hidden.style_by_level.dash",
              "ui.band1.spacing": "fill.spacing", "ui.band1.angle": "fill.angles"}


def test_every_fill_and_line_field_of_the_request_has_a_control(seen: dict[str, Any]) -> None:
    shown = set(step(seen, "loaded")["paths"])
    covered = {p for p in shown if not p.startswith("ui.")} | {_ASSEMBLED[p] for p in shown if p in _ASSEMBLED}
    wanted = {p for p in _leaf_paths(RenderRequest) if p.startswith(("fill.", "lines."))}
    assert sorted(wanted - covered) == []

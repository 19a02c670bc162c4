"""The fill drawn in flushed runs (``fill.draw_in_scenes``) and the process heap kept between
frames (``renderer.gl.heap``): neither may change a pixel.

Oracles: the runs tile the faces in order, once each (a recording stand-in for the VAO); the
frame drawn in runs against the same frame drawn as one draw (the run length monkeypatched
past the face count), for the indexed surface, the soup of the 1D-texture wireframe and the
folded texture silhouette, single- and multisampled; the heap settings applied in a fresh
process and an operator's variable left alone; the kernel's page-fault count per frame.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import moderngl
import numpy as np
import pytest

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.gl import raw
from renderer.raster.passes import fill

ROOT = Path(__file__).resolve().parents[3]


class Recorder:
    """An indexed VAO's stand-in: moderngl only binds it, the runs are drawn through
    ``raw.draw_indexed_triangles`` (recorded by the test)."""

    index_buffer = object()

    def __init__(self) -> None:
        self.calls: list[tuple[int, int]] = []

    def render(self, mode: int, *, vertices: int) -> None:
        assert mode == moderngl.TRIANGLES and vertices == 0

    def draw(self, count: int, first: int) -> None:
        self.calls.append((first, count))


@pytest.mark.parametrize("faces", [1, 7, fill.SCENE_FACES, fill.SCENE_FACES + 1, 5 * fill.SCENE_FACES - 3,
                                   100 * fill.SCENE_FACES + 11])
def test_runs_cover_every_face_once_in_order(faces: int, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fill.raw, "flush", lambda: None)
    vao = Recorder()
    monkeypatch.setattr(raw, "draw_indexed_triangles", vao.draw)
    fill.draw_in_scenes(vao, faces)  # type: ignore[arg-type]
    starts = [first for first, _ in vao.calls]
    assert starts[0] == 0 and all(first % 3 == 0 and count % 3 == 0 and count > 0 for first, count in vao.calls)
    assert all(a + n == b for (a, n), b in zip(vao.calls, starts[1:], strict=False))
    assert sum(count for _, count in vao.calls) == 3 * faces
    assert len(vao.calls) <= fill.MAX_SCENES
    assert len(vao.calls) == min(fill.MAX_SCENES, -(-faces // fill.SCENE_FACES))


CASES: list[dict[str, Any]] = [
    {"preset": "toon"},
    {"preset": "technical"},
    {"preset": "toon", "lines": {"wireframe": {"enabled": True, "method": "texture"}}},
    {"preset": "toon", "lines": {"silhouette": {"method": "texture"}}},
    {"preset": "toon", "lines": {"silhouette": {"method": "image_space"}}},
]


@pytest.mark.parametrize("antialias", [1, 4])
@pytest.mark.parametrize("params", CASES, ids=lambda p: str(p.get("lines", p["preset"])))
def test_a_fill_in_runs_draws_what_one_draw_does(
        renderer: Renderer, meshes_dir: Path, params: dict[str, Any], antialias: int,
        monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    request = RenderRequest.model_validate({**params, "output": {"width": 320, "height": 320, "antialias": antialias}})
    monkeypatch.setattr(fill, "SCENE_FACES", 5000)  # the bunny's 69k faces in 8 runs
    runs = renderer.render(prepared, request).image
    monkeypatch.setattr(fill, "SCENE_FACES", 1 << 30)
    whole = renderer.render(prepared, request).image
    assert np.array_equal(runs, whole)


def _heap_settings(env: dict[str, str]) -> str:
    """Whether a fresh process that made a Renderer under ``env`` has the heap settings
    (glibc's ``mallopt`` accepting them)."""
    code = ("from renderer.gl import heap; from renderer import Renderer; r = Renderer(); "
            "print(heap.keep_frame_heap(), flush=True); r.close()")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True,
                         timeout=120, check=True)
    return out.stdout.strip()


def test_the_heap_settings_apply_unless_the_operator_set_them() -> None:
    base = {k: v for k, v in os.environ.items() if not k.startswith("MALLOC_")}
    base["PYTHONPATH"] = str(ROOT)
    assert _heap_settings(base) == "True"
    assert _heap_settings({**base, "MALLOC_TRIM_THRESHOLD_": "131072"}) == "False"


_FAULTS = """
import resource
from pathlib import Path
from api_schemas.request import RenderRequest
from renderer import Renderer
r = Renderer()
p = r.load(Path({mesh!r}).read_bytes(), "stanford-bunny.obj")
q = RenderRequest.model_validate({{"preset": "toon", "output": {{"width": 1024, "height": 1024, "antialias": 1}}}})
for _ in range(3):
    r.render(p, q)
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(4):
    r.render(p, q)
print((resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before) / 4)
"""


def test_frames_do_not_fault_their_bins_in_again(meshes_dir: Path) -> None:
    """Page faults per frame after warm-up in a fresh process, counted by the kernel (no
    clock involved): with glibc's defaults the heap was trimmed after every frame and a
    1024² bunny toon frame faulted ~1,500 pages in again."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("MALLOC_")}
    env["PYTHONPATH"] = str(ROOT)
    code = _FAULTS.format(mesh=str(meshes_dir / "stanford-bunny.obj"))
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True,
                         timeout=120, check=True)
    per_frame = float(out.stdout.strip())
    assert per_frame < 500, per_frame

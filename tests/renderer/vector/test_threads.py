"""The vector path on both cores: the work split into contiguous parts and put back in order
gives what one part gives; the item buffer drawn without the GIL is moderngl's; the blocked
projection is the whole-array expression."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from item_reference import moderngl_items

from api_schemas.request import RenderRequest
from renderer.camera import make_view, screen_box
from renderer.gl.item_buffer import ItemTarget
from renderer.plan import plan_frame
from renderer.vector import screen as screen_module
from renderer.vector import threads
from renderer.vector import visibility as visibility_module
from renderer.vector.drawing import Fill, build_drawing, mesh_edge_runs, work_ahead
from renderer.vector.screen import Screen
from renderer.vector.svg import write_svg
from renderer.vector.visibility import edge_faces_of, edge_prepass, edge_runs

SIZE = 512
ROOT = Path(__file__).resolve().parents[3]


def test_split_makes_contiguous_parts_of_about_equal_weight() -> None:
    weight = np.random.default_rng(1).uniform(1, 10, 1000)
    parts = threads.split(weight, 10.0, parts=4)
    assert [p.start for p in parts] == [0, *(p.stop for p in parts[:-1])] and parts[-1].stop == 1000
    sums = [weight[p].sum() for p in parts]
    assert len(parts) == 4 and max(sums) - min(sums) <= 2 * weight.max()
    assert threads.split(weight, weight.sum(), parts=4) == [slice(0, 1000)]  # too little for two
    assert threads.split(np.zeros(0), 1.0, parts=2) == [slice(0, 0)]


def test_map_parts_and_run_each_keep_the_callers_order() -> None:
    parts = threads.split(np.ones(100), 1.0, parts=2)
    assert threads.map_parts(lambda p: (p.start, p.stop), parts) == [(p.start, p.stop) for p in parts]
    calls = [lambda i=i: i * i for i in range(9)]  # type: ignore[misc]
    for least in (0.0, 1e9):  # shared out, and in one thread
        assert threads.run_each(calls, [float(i % 4) for i in range(9)], least) == [i * i for i in range(9)]


def _bunny_case(renderer: Any, meshes_dir: Path) -> tuple[Any, Any, Screen, np.ndarray]:
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    request = RenderRequest.model_validate({"preset": "hidden_line", "output": {"format": "svg",
                                                                                 "width": SIZE, "height": SIZE}})
    view = make_view(request.camera, prepared.center, prepared.radius, SIZE, SIZE)
    plan = plan_frame(prepared, request, view, vector=True)
    with renderer.current:  # the renderer's pooled target (a released one leaves a GL error behind)
        target = renderer.items.get((SIZE, SIZE), lambda: ItemTarget(renderer.ctx, SIZE, SIZE))
        items = target.draw(renderer.programs["item"], renderer._gpu(prepared), view.mvp)
    return prepared, plan, Screen.project(prepared.mesh.vertices, prepared.mesh.faces, view), items


def _same(a: Any, b: Any) -> bool:
    return all(np.array_equal(getattr(a, k), getattr(b, k)) for k in ("edge", "t0", "t1", "visible"))


@pytest.mark.parametrize("parts", [2, 3, 7])
def test_runs_in_parts_are_the_runs_in_one(renderer, meshes_dir, monkeypatch, parts: int) -> None:  # type: ignore[no-untyped-def]
    prepared, plan, screen, items = _bunny_case(renderer, meshes_dir)
    f = prepared.features
    edges = np.concatenate([line.edges for line in plan.lines])
    faces = edge_faces_of(edges, f.edges, f.edge_faces)
    monkeypatch.setattr(visibility_module, "PART_SAMPLES", 10**12)
    whole = edge_runs(screen, edges, faces, items, 1, neighbours=prepared.face_neighbours)
    monkeypatch.setattr(visibility_module, "PART_SAMPLES", 1)
    monkeypatch.setattr(threads, "thread_count", lambda: parts)
    split = edge_runs(screen, edges, faces, items, 1, neighbours=prepared.face_neighbours)
    assert len(whole.edge) > 1000 and _same(whole, split)


def test_line_sets_traced_as_one_job_are_traced_alone(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    prepared, plan, screen, items = _bunny_case(renderer, meshes_dir)
    f = prepared.features
    together = mesh_edge_runs(prepared, plan.lines, screen, items, 1)
    assert len(together) == len(plan.lines) >= 2
    for i, line in enumerate(plan.lines):
        faces = edge_faces_of(line.edges, f.edges, f.edge_faces)
        alone = edge_runs(screen, line.edges, faces, items, 1, neighbours=prepared.face_neighbours)
        assert np.array_equal(together[i][0], faces) and _same(together[i][1], alone), line.kind


def test_item_buffer_drawn_without_the_gil_is_moderngls(renderer, meshes_dir) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load((meshes_dir / "fandisk.obj").read_bytes(), "fandisk.obj")
    view = make_view(RenderRequest.model_validate({}).camera, prepared.center, prepared.radius, SIZE, SIZE)
    with renderer.current:
        gpu, program = renderer._gpu(prepared), renderer.programs["item"]
        target = renderer.items.get((SIZE, SIZE), lambda: ItemTarget(renderer.ctx, SIZE, SIZE))
        box = screen_box(view, prepared.mesh.bounds, (SIZE, SIZE), margin=2)
        got = target.draw(program, gpu, view.mvp, box)
        want = moderngl_items(target, program, gpu, view.mvp)  # the reference: moderngl's own draw
    assert np.count_nonzero(want) > 1000 and np.array_equal(got, want)


def test_projection_in_blocks_is_the_whole_array_expression(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(5)
    vertices = rng.uniform(-1, 1, (1000, 3)).astype(np.float32)
    vertices[::7] *= 40.0  # some behind the eye
    view = make_view(RenderRequest.model_validate({"camera": {"fov": 50.0}}).camera, np.zeros(3), 1.0, 300, 200)
    monkeypatch.setattr(screen_module, "BLOCK", 64)
    got = Screen.project(vertices, np.zeros((0, 3), np.int32), view)
    m = view.mvp
    homo = vertices.astype(np.float64) @ m[:, :3].T + m[:, 3]
    in_front = homo[:, 3] > 1e-12
    ndc = homo[:, :3] / np.where(in_front, homo[:, 3], 1.0)[:, None]
    want = np.stack([(ndc[:, 0] * 0.5 + 0.5) * 300, (0.5 - ndc[:, 1] * 0.5) * 200, ndc[:, 2]], axis=1)
    assert not in_front.all() and in_front.any()
    assert got.points.tobytes() == want.tobytes() and np.array_equal(got.in_front, in_front)


def test_a_workers_limit_caps_the_threads(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(threads.os, "sched_getaffinity", lambda pid: {0, 1, 2, 3})
    try:
        threads.limit(1)
        assert threads.thread_count() == 1
        assert threads.split(np.ones(100), 1.0) == [slice(0, 100)]  # one thread: one part
        threads.limit(None)
        assert threads.thread_count() == min(threads.MAX_THREADS, 4)
    finally:
        threads.limit(None)


def test_a_forked_child_makes_its_own_pool() -> None:
    # in a fresh interpreter (forking this test process, with its GL context and threads,
    # is unsafe in itself): the parent's pool exists, the forked child uses the threads
    script = """
import os, sys
import numpy as np
from renderer.vector import threads
parts = threads.split(np.ones(100), 1.0, parts=2)
here = threads.map_parts(lambda p: p.stop, parts)
pid = os.fork()
if pid == 0:
    os._exit(0 if threads.map_parts(lambda p: p.stop, parts) == here else 3)
_, status = os.waitpid(pid, 0)
sys.exit(os.waitstatus_to_exitcode(status))
"""
    done = subprocess.run([sys.executable, "-c", script], cwd=ROOT, timeout=60, capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert done.returncode == 0, done.stderr[-2000:]


@pytest.mark.parametrize("size", [512, 48])  # the buffer resolves the bunny's faces, and does not
@pytest.mark.parametrize("rings", [True, False])
def test_runs_from_a_prepass_made_ahead_are_the_runs(renderer, meshes_dir, size: int, rings: bool) -> None:  # type: ignore[no-untyped-def]
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    request = RenderRequest.model_validate({"preset": "hidden_line", "output": {"format": "svg",
                                                                                 "width": size, "height": size}})
    view = make_view(request.camera, prepared.center, prepared.radius, size, size)
    plan = plan_frame(prepared, request, view, vector=True)
    with renderer.current:
        target = renderer.items.get((size, size), lambda: ItemTarget(renderer.ctx, size, size))
        items = target.draw(renderer.programs["item"], renderer._gpu(prepared), view.mvp)
    screen = Screen.project(prepared.mesh.vertices, prepared.mesh.faces, view)
    f = prepared.features
    edges = np.concatenate([line.edges for line in plan.lines])
    faces = edge_faces_of(edges, f.edges, f.edge_faces)
    want = edge_runs(screen, edges, faces, items, 1, neighbours=prepared.face_neighbours)
    ahead = edge_prepass(screen, edges, items.shape, 1, rings=rings)
    got = edge_runs(screen, edges, faces, items, 1, neighbours=prepared.face_neighbours, prepass=ahead)
    assert len(want.edge) > 0 and _same(want, got)
    drawn = build_drawing(prepared, plan, items, 1, (size, size), "{}", Fill())
    again = build_drawing(prepared, plan, items, 1, (size, size), "{}", Fill(),
                          ahead=work_ahead(prepared, plan, items.shape, 1))
    assert write_svg(drawn) == write_svg(again)

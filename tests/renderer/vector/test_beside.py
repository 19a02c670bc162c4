"""``threads.beside``: work on a thread of its own while the caller draws (the styled PNG's
strokes traced beside the frame's submission), or, with one CPU, in the caller's thread when
it asks for the result. Oracles: the thread each call ran in, when it ran, its result or
exception; the styled PNG traced beside the frame against the same PNG with one CPU."""

from __future__ import annotations

import threading
from pathlib import Path

import numpy as np
import pytest

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.vector import threads

STYLED = {"lines": {"silhouette": {"stroke": {"taper": {"start": 12.0, "end": 12.0},
                                              "thickness_by_depth": {"near": 1.4, "far": 0.5}}},
                    "crease": {"stroke": {"dash": [6.0, 3.0]}}}}


def test_beside_runs_on_its_own_thread_and_may_share_out_work(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(threads, "thread_count", lambda: 2)

    def job() -> tuple[str, list[int]]:  # the pool's threads are free for its own parts
        parts = threads.split(np.ones(100), 1.0, parts=2)
        return threading.current_thread().name, threads.map_parts(lambda p: p.stop - p.start, parts)

    name, sizes = threads.beside(job).result(timeout=30)
    assert name.startswith("inkmesh-beside") and len(sizes) == 2 and sum(sizes) == 100


def test_with_one_cpu_beside_runs_when_asked(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(threads, "thread_count", lambda: 1)
    ran: list[str] = []

    def job() -> int:
        ran.append(threading.current_thread().name)
        return 7

    later = threads.beside(job)
    assert ran == []  # not yet: the caller's own work comes first
    assert later.result() == 7 and later.result() == 7 and ran == [threading.current_thread().name]

    def fails() -> None:
        raise ValueError("traced wrong")

    with pytest.raises(ValueError, match="traced wrong"):
        threads.beside(fails).result()


def test_the_styled_png_traced_beside_is_the_one_traced_after(renderer: Renderer, meshes_dir: Path,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    prepared = renderer.load((meshes_dir / "stanford-bunny.obj").read_bytes(), "stanford-bunny.obj")
    for antialias in (1, 4):
        request = RenderRequest.model_validate({**STYLED, "output": {"width": 384, "height": 384,
                                                                     "antialias": antialias}})
        beside = renderer.render(prepared, request).image
        with monkeypatch.context() as m:
            m.setattr(threads, "thread_count", lambda: 1)
            after = renderer.render(prepared, request).image
        assert np.array_equal(beside, after)
        assert (beside[..., :3] < 64).all(axis=-1).sum() > 500  # strokes were drawn

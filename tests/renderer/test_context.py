"""A Renderer draws into its own context whatever else is current in the thread.

EGL has one current context per thread and every new context takes it over; a Renderer
that did not make its own current would draw into someone else's (a wrong image) and leave
theirs unbound (a crash in their next call). Each case is byte-compared with a lone render.
"""

from __future__ import annotations

from collections.abc import Iterator

import moderngl
import pytest

from api_schemas.request import RenderRequest
from renderer import Renderer
from renderer.gl import raw

PNG = RenderRequest.model_validate({"output": {"width": 256, "height": 256}})
SVG = RenderRequest.model_validate({"preset": "technical",
                                    "output": {"width": 128, "height": 128, "format": "svg"}})


def foreign_context() -> moderngl.Context:
    return moderngl.create_standalone_context(backend="egl", libgl="libGL.so.1", libegl="libEGL.so.1")


def draws_red(ctx: moderngl.Context) -> bool:
    """Use ``ctx`` as an application would (it must be current): clear a framebuffer, read it."""
    fbo = ctx.simple_framebuffer((4, 4))
    fbo.use()
    fbo.clear(1.0, 0.0, 0.0, 1.0)
    ok = fbo.read()[:3] == b"\xff\x00\x00"
    fbo.release()
    return ok


@pytest.fixture(scope="module")
def fandisk(meshes_dir) -> bytes:  # type: ignore[no-untyped-def]
    return (meshes_dir / "fandisk.obj").read_bytes()


@pytest.fixture(scope="module")
def lone(fandisk: bytes) -> Iterator[tuple[bytes, bytes]]:
    """PNG and SVG bytes of a Renderer alone in its thread."""
    r = Renderer()
    m = r.load(fandisk, "fandisk.obj")
    yield r.render(m, PNG).png(), r.render(m, SVG).svg()
    r.close()


def test_the_issue_snippet_renders_the_same_after_a_foreign_context(fandisk: bytes, lone: tuple[bytes, bytes]) -> None:
    r = Renderer()
    m = r.load(fandisk, "f.obj")
    a = r.render(m, PNG).png()
    other = foreign_context()
    assert r.render(m, PNG).png() == a == lone[0]
    assert draws_red(other), "the foreign context was left unbound after the render"
    other.release()
    r.close()


def test_two_renderers_interleaved(fandisk: bytes, lone: tuple[bytes, bytes]) -> None:
    first, second = Renderer(), Renderer()
    m1, m2 = first.load(fandisk, "fandisk.obj"), second.load(fandisk, "fandisk.obj")
    for _ in range(3):
        assert first.render(m1, PNG).png() == lone[0]
        assert second.render(m2, PNG).png() == lone[0]
        assert first.render(m1, SVG).svg() == lone[1]
        assert second.render(m2, SVG).svg() == lone[1]
    first.close()
    assert second.render(m2, PNG).png() == lone[0]  # closing one leaves the other whole
    second.close()


def test_foreign_context_used_between_renders_and_lazy_images(fandisk: bytes, lone: tuple[bytes, bytes]) -> None:
    r = Renderer()
    m = r.load(fandisk, "fandisk.obj")
    other = foreign_context()
    for _ in range(3):
        assert draws_red(other)
        result = r.render(m, PNG)
        assert draws_red(other)
        assert result.png() == lone[0]
    svg = r.render(m, SVG)
    assert draws_red(other)
    svg.image  # noqa: B018  (an SVG render draws its raster only now, in its own context)
    assert draws_red(other)
    assert svg.svg() == lone[1]
    r.close()
    assert draws_red(other), "closing the Renderer unbound the foreign context"
    other.release()


def test_the_callers_binding_is_restored_exactly(fandisk: bytes) -> None:
    other = foreign_context()
    before = raw.egl_current()
    r = Renderer()  # creating one must not steal the caller's binding either
    assert raw.egl_current() == before
    m = r.load(fandisk, "fandisk.obj")
    r.render(m, PNG).png()
    assert raw.egl_current() == before
    r.close()
    assert raw.egl_current() == before
    other.release()

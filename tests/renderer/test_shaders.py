"""Shader sources: every program compiles; includes resolve with #line; errors name files."""

from __future__ import annotations

import pytest

from renderer.errors import ShaderError
from renderer.gl import shaders
from renderer.gl.shaders import PROGRAMS, ProgramSpec, compile_program, preprocess


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_every_program_compiles(renderer, name: str) -> None:  # type: ignore[no-untyped-def]
    with renderer.current:
        program = compile_program(renderer.ctx, PROGRAMS[name])
        assert program.glo > 0
        program.release()


def test_include_is_spliced_with_line_directives() -> None:
    source, files = preprocess("toon.frag", {"ANSWER": 42})
    lines = source.splitlines()
    assert lines[0].startswith("#version") and lines[1] == "#define ANSWER 42"
    assert files == ["toon.frag", "include/lighting.glsl", "include/ramp.glsl", "include/asset.glsl",
                     "include/wire_texture.glsl", "include/wire_edges.glsl", "include/line_aa.glsl",
                     "include/silhouette_ink.glsl", "include/sphere_map.glsl",
                     "include/gbuffer.glsl"]
    assert "#line 1 1" in lines and "#line 1 2" in lines
    assert not any(line.lstrip().startswith("#include") for line in lines)


def test_missing_include_names_the_file(monkeypatch: pytest.MonkeyPatch) -> None:
    real = shaders._read
    monkeypatch.setattr(shaders, "_read", lambda n: '#version 330 core\n#include "nope.glsl"\n' if n == "x.frag" else real(n))
    with pytest.raises(ShaderError, match="include/nope.glsl"):
        preprocess("x.frag")


def test_include_cycle_is_an_error(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = {"x.frag": '#include "a.glsl"\n', "include/a.glsl": '#include "b.glsl"\n',
            "include/b.glsl": '#include "a.glsl"\n'}
    monkeypatch.setattr(shaders, "_read", lambda n: fake[n])
    with pytest.raises(ShaderError, match="cycle"):
        preprocess("x.frag")


def test_compile_error_points_at_the_included_file(renderer, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    fake = {
        "bad.vert": "#version 330 core\nin vec3 in_position;\nvoid main() { gl_Position = vec4(in_position, 1.0); }\n",
        "bad.frag": '#version 330 core\n#include "broken.glsl"\nout vec4 out_color;\nvoid main() { out_color = vec4(1.0); }\n',
        "include/broken.glsl": "float f() {\n  return undefined_symbol;\n}\n",
    }
    monkeypatch.setattr(shaders, "_read", lambda n: fake[n])
    with renderer.current, pytest.raises(ShaderError, match=r"include/broken\.glsl:2"):
        compile_program(renderer.ctx, ProgramSpec("bad.vert", "bad.frag"))
    with renderer.current:
        renderer.ctx.error  # noqa: B018  (reading the error clears it: none for the next test)

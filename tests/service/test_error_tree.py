"""service/errors.py draws the whole error tree once: the drawing is the classes' real
hierarchy, names every class, and gives each the status service/http/problems.py answers."""

from __future__ import annotations

import re

import pytest

from renderer import errors as renderer_errors
from service import errors as service_errors
from service.http.problems import kind_of

ROW = re.compile(r"^(?P<indent> *)(?P<name>[A-Z]\w+)\s+(?P<status>\d{3})?")


def drawn() -> list[tuple[int, str, int | None]]:
    """``(depth, class name, status)`` for each row of the tree in the module docstring."""
    doc = service_errors.__doc__ or ""
    block = doc.split("::", 1)[1].split("\n\n")[1]
    rows = []
    for line in block.splitlines():
        match = ROW.match(line.removeprefix("    "))
        assert match, line
        status = match["status"]
        rows.append((len(match["indent"]) // 2, match["name"], int(status) if status else None))
    return rows


def error_class(name: str) -> type[Exception]:
    cls = getattr(service_errors, name, None) or getattr(renderer_errors, name)
    assert isinstance(cls, type) and issubclass(cls, renderer_errors.InkmeshError), name
    return cls


def test_the_drawing_is_the_class_hierarchy() -> None:
    parents: list[type[Exception]] = []
    for depth, name, _ in drawn():
        cls = error_class(name)
        del parents[depth:]
        if parents:
            assert cls.__bases__ == (parents[-1],), name
        parents.append(cls)


def test_every_error_class_is_drawn() -> None:
    names = {name for _, name, _ in drawn()}
    for module in (renderer_errors, service_errors):
        for value in vars(module).values():
            if isinstance(value, type) and issubclass(value, renderer_errors.InkmeshError):
                assert value.__name__ in names, value


@pytest.mark.parametrize(("name", "status"), [(n, s) for _, n, s in drawn() if s is not None])
def test_each_class_answers_the_drawn_status(name: str, status: int) -> None:
    cls = error_class(name)
    assert kind_of(cls.__new__(cls)).status == status

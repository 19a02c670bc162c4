"""Params parsing: JSON errors and schema errors become 422s with field paths; Accept."""

from __future__ import annotations

import pytest

from service.errors import InvalidParams, NotAcceptable
from service.http.params import finalize, negotiate, parse_params
from service.settings import Settings


def test_absent_params_mean_all_defaults() -> None:
    assert parse_params(None) == parse_params("{}")


def test_malformed_json_is_invalid_params_at_params() -> None:
    with pytest.raises(InvalidParams) as info:
        parse_params('{"output": ')
    assert info.value.errors[0]["loc"] == ["params"]
    assert "invalid JSON" in str(info.value)


def test_a_schema_error_carries_pydantics_path_under_params() -> None:
    with pytest.raises(InvalidParams) as info:
        parse_params('{"output": {"width": -3}}')
    assert info.value.errors[0]["loc"] == ["params", "output", "width"]


def test_a_json_array_is_refused() -> None:
    with pytest.raises(InvalidParams, match="JSON object"):
        parse_params("[1, 2]")


@pytest.mark.parametrize(("accept", "fmt"), [
    (None, "png"), ("*/*", "png"), ("image/png", "png"), ("image/svg+xml", "svg"),
    ("image/png;q=0.5, image/svg+xml", "svg"), ("image/*, image/svg+xml;q=0.1", "png"),
])
def test_accept_picks_the_format(accept: str | None, fmt: str) -> None:
    assert negotiate(accept) == fmt


def test_accept_without_an_image_format_is_not_acceptable() -> None:
    with pytest.raises(NotAcceptable, match="image/png"):
        negotiate("text/html")


def test_an_explicit_format_wins_over_accept(tmp_path: object) -> None:
    settings = Settings(workers=1)
    request = finalize(parse_params('{"output": {"format": "png"}}'), accept="image/svg+xml",
                       settings=settings, loc=("params",))
    assert request.output.format == "png"


def test_a_size_over_the_server_limit_is_invalid_params_with_the_path() -> None:
    settings = Settings(workers=1, max_width=256)
    with pytest.raises(InvalidParams) as info:
        finalize(parse_params('{"output": {"width": 300}}'), accept=None, settings=settings, loc=("params",))
    assert info.value.errors[0]["loc"] == ["params", "output", "width"]
    assert "INKMESH_MAX_WIDTH" in str(info.value)

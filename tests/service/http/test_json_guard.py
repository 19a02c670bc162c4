"""The JSON bounds, and a fuzz of the params parser: whatever text arrives, the answer is
a RenderRequest or InvalidParams (a 422 that renders as problem+json), never anything else."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from api_schemas.request import RenderRequest
from service.errors import InvalidParams
from service.http.json_guard import MAX_DEPTH, MAX_NUMBER_CHARS, check_json
from service.http.params import parse_params
from service.http.problems import problem_for


@pytest.mark.parametrize(("text", "needle", "kind"), [
    ("[" * 100_000, "100000 levels deep", "json_too_deep"),
    ('{"a":' * 5_000 + "1" + "}" * 5_000, "5000 levels deep", "json_too_deep"),
    ('{"output": {"width": ' + "9" * 5_000 + "}}", "5,000 characters long", "json_number_too_long"),
    ('{"camera": {"distance": 1e' + "9" * 100 + "}}", "characters long", "json_number_too_long"),
    ('{"output": ', "invalid JSON", "json_invalid"),
])
def test_hostile_params_are_invalid_params_naming_the_bound(text: str, needle: str, kind: str) -> None:
    with pytest.raises(InvalidParams) as info:
        parse_params(text)
    assert needle in str(info.value)
    assert info.value.errors == [{"loc": ["params"], "msg": info.value.errors[0]["msg"], "type": kind}]


def test_brackets_inside_strings_do_not_count_as_depth() -> None:
    check_json(json.dumps({"a": "[" * 10_000, "b": '\\"{{{{'}).encode(), ("body",))


def test_the_bounds_sit_well_above_any_real_request() -> None:
    deepest = json.dumps(RenderRequest.model_validate({"preset": "technical"}).model_dump(mode="json"))
    check_json(deepest.encode(), ("body",))
    check_json(("[" * MAX_DEPTH + "]" * MAX_DEPTH).encode(), ("body",))
    check_json(("1" * MAX_NUMBER_CHARS).encode(), ("body",))
    with pytest.raises(InvalidParams):
        check_json(("[" * (MAX_DEPTH + 1)).encode(), ("body",))


def test_bytes_that_are_not_utf8_are_invalid_params() -> None:
    with pytest.raises(InvalidParams, match="not UTF-8"):
        check_json(b'{"output": "\xff"}', ("body",))


JSON_ALPHABET = '{}[]",:0123456789.eE-+ \\ntrufalsu'
json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=True) | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(
        st.sampled_from(["output", "width", "camera", "lines", "fill", "preset", "mode", "x"]) | st.text(max_size=4),
        children, max_size=4),
    max_leaves=20,
)
jsonish = (json_values.map(json.dumps)
           | st.text(alphabet=JSON_ALPHABET, max_size=200)
           | st.builds(lambda n, c: c * n, st.integers(0, 3000), st.sampled_from(["[", "{\"a\":", "9", "-", "\"\\"]))
           | st.builds(lambda a, b: a + b, json_values.map(json.dumps), st.text(alphabet=JSON_ALPHABET, max_size=20)))


@settings(max_examples=400, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(jsonish)
def test_the_params_parser_answers_every_text_with_a_request_or_a_422(text: str) -> None:
    try:
        parse_params(text)
    except InvalidParams as exc:
        response = problem_for(exc, "/v1/render")
        assert response.status_code == 422
        assert json.loads(response.body)["errors"]


def test_many_shallow_brackets_are_counted_by_depth_not_by_number() -> None:
    """More opening brackets than MAX_DEPTH takes the full scan: shallow passes, deep fails."""
    check_json(json.dumps([{"a": [1]} for _ in range(10 * MAX_DEPTH)]).encode(), ("body",))
    nested = "[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1)
    with pytest.raises(InvalidParams, match=f"nested {MAX_DEPTH + 2} levels deep"):
        check_json(("[" + "[1]," * (10 * MAX_DEPTH) + nested + "]").encode(), ("body",))

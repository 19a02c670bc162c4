"""Bounds on untrusted JSON, checked on the raw text before it is parsed or validated.

Python's ``json`` recurses once per nesting level (a document nested thousands deep raises
``RecursionError``) and refuses integers over 4,300 digits with a bare ``ValueError``; the
preset merge and pydantic recurse too. No render request needs more than a few levels or a
number longer than a float's repr, so anything past :data:`MAX_DEPTH` or
:data:`MAX_NUMBER_CHARS` is an :class:`~service.errors.InvalidParams` (422) naming the bound,
found without recursing: strings are blanked, then brackets are summed (numpy), so even a
64 MB body is scanned in milliseconds. A body with at most :data:`MAX_DEPTH` opening brackets
cannot nest deeper, so a render request (a handful of brackets) skips the sum: it cost a
quarter of a millisecond per request, the API process's largest single cost on a render by id.
"""

from __future__ import annotations

import json
import re
from typing import Any

import numpy as np

from service.errors import InvalidParams
from service.http.problems import summarize

MAX_DEPTH = 32  # a RenderRequest is at most 4 levels deep
MAX_NUMBER_CHARS = 64  # a float64's repr is at most 24 characters
_STRING = re.compile(rb'"(?:[^"\\]|\\.)*"', re.DOTALL)
_LONG_NUMBER = re.compile(rb"[-+0-9.eE]{%d,}" % (MAX_NUMBER_CHARS + 1))


def check_json(raw: bytes, loc: tuple[str, ...]) -> None:
    """Raise :class:`InvalidParams` at ``loc`` when ``raw`` (JSON text) is not UTF-8, nests
    deeper than :data:`MAX_DEPTH` or holds a number longer than :data:`MAX_NUMBER_CHARS`."""
    try:
        raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        _refuse(loc, f"invalid JSON: not UTF-8 text (invalid byte at position {exc.start})", "json_invalid")
    bare = _STRING.sub(b'""', raw)
    if bare.count(b"[") + bare.count(b"{") > MAX_DEPTH and (depth := _depth(bare)) > MAX_DEPTH:
        _refuse(loc, f"JSON nested {depth} levels deep; at most {MAX_DEPTH} levels are accepted", "json_too_deep")
    number = _LONG_NUMBER.search(bare)
    if number is not None:
        _refuse(loc, f"JSON number {len(number.group()):,} characters long; at most "
                f"{MAX_NUMBER_CHARS} characters are accepted", "json_number_too_long")


def _depth(bare: bytes) -> int:
    """The deepest nesting of ``bare`` (JSON text with its strings blanked)."""
    codes = np.frombuffer(bare, np.uint8)
    # depth after each byte: +1 at [ or {, -1 at ] or }
    steps = np.isin(codes, (ord("["), ord("{"))).astype(np.int32) - np.isin(codes, (ord("]"), ord("}")))
    return int(np.cumsum(steps).max(initial=0))


def loads(text: str, loc: tuple[str, ...]) -> Any:
    """``text`` parsed as JSON after :func:`check_json`; malformed JSON is InvalidParams too."""
    check_json(text.encode("utf-8", "surrogatepass"), loc)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        _refuse(loc, f"invalid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}", "json_invalid")
    except ValueError as exc:  # e.g. a lone surrogate escape Python cannot represent
        _refuse(loc, f"invalid JSON: {exc}", "json_invalid")


def _refuse(loc: tuple[str, ...], msg: str, kind: str) -> Any:
    errors = [{"loc": list(loc), "msg": msg, "type": kind}]
    raise InvalidParams(summarize(errors), errors)

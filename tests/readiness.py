"""Waiting for a server under test to answer ``/readyz`` with 200 (every worker warm).

Import as ``from readiness import wait_ready`` (``tests/`` is on ``sys.path``)."""

from __future__ import annotations

import time
from collections.abc import Callable

import httpx


def wait_ready(url: str, *, timeout_s: float, alive: Callable[[], str | None] = lambda: None,
               poll_s: float = 0.1) -> None:
    """Poll ``url``/readyz until 200. ``alive()`` returns why the server can no longer come up
    (its process exited, its thread died), or None while it still may; either that or the
    timeout fails the test with the reason."""
    end = time.monotonic() + timeout_s
    while True:
        try:
            if httpx.get(url + "/readyz", timeout=5).status_code == 200:
                return
        except httpx.TransportError:
            pass
        gone = alive()
        if gone is not None:
            raise AssertionError(f"the server at {url} will not become ready: {gone}")
        if time.monotonic() > end:
            raise AssertionError(f"the server at {url} is not ready after {timeout_s} s")
        time.sleep(poll_s)

"""Fixtures of the access tests: a live server with API keys on (disk store)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from keyed import keys_file
from liveserver import LiveServer, base_settings, start_server, stop_server


@pytest.fixture(scope="session")
def keyed_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    """Two keys (alice, bob), one worker, a per-key store cap of 2 kB (two cube entries fit, three do not)."""
    directory = tmp_path_factory.mktemp("keyed")
    live = start_server(base_settings(directory / "store", workers=1, api_keys_file=keys_file(directory),
                                      store_key_max_bytes=2_000))
    yield live
    stop_server(live)

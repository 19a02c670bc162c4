"""Fixtures of the contract tests: one live server (the service tests' ``liveserver``
helpers) that the schemathesis run and both generated clients talk to."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
# liveserver.py sits beside the service tests' conftest: reuse it rather than copy it; and
# the generated Python client is imported from its source tree (test_python_client.py also
# checks that it installs as the package inkmesh-client)
sys.path.insert(0, str(REPO / "tests" / "service"))
sys.path.insert(0, str(REPO / "clients" / "python"))

from liveserver import LiveServer, base_settings, start_server, stop_server  # noqa: E402


@pytest.fixture(scope="session")
def contract_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    """One worker, output capped at 256 px (fuzzed renders stay cheap on llvmpipe)."""
    live = start_server(base_settings(tmp_path_factory.mktemp("contract-store"), workers=1,
                                      fault_injection=False, max_width=256, max_height=256))
    yield live
    stop_server(live)

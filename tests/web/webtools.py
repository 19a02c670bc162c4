"""Names the web tests share (not in conftest.py: several conftest modules exist in tests/,
so ``from conftest import ...`` would depend on which one was imported first)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from service.settings import Settings

REPO = Path(__file__).resolve().parents[2]
WEB = REPO / "web"
CHROMIUM = Path("/usr/bin/chromium")


@dataclass
class WebServer:
    url: str
    settings: Settings

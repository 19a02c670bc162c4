"""Names the web tests share (not in conftest.py: several conftest modules exist in tests/,
so ``from conftest import ...`` would depend on which one was imported first)."""

from __future__ import annotations

import socket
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


def free_socket() -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind(("127.0.0.1", 0))
    return sock

"""Helpers of the access tests: a keys file and clients that present a key."""

from __future__ import annotations

import json
from pathlib import Path

import httpx
from liveserver import LiveServer

from service.keys import hash_key

KEYS = {"alice": "alice-key-0123456789", "bob": "bob-key-9876543210"}


def keys_file(directory: Path, limits: dict[str, dict[str, object]] | None = None) -> Path:
    path = directory / "keys.json"
    entries = {name: {"sha256": hash_key(key), **(limits or {}).get(name, {})} for name, key in KEYS.items()}
    path.write_text(json.dumps(entries), encoding="utf-8")
    return path


def keyed(live: LiveServer, name: str, *, header: str = "bearer") -> httpx.Client:
    key = KEYS[name]
    headers = {"Authorization": f"Bearer {key}"} if header == "bearer" else {"X-API-Key": key}
    return httpx.Client(base_url=live.url, timeout=60, headers=headers)

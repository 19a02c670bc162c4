"""service.keys: the keys file, constant-time identification, reload keeping keys on error."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from service.keys import KeyRing, KeysFileError, hash_key


def write(path: Path, keys: dict[str, object]) -> Path:
    path.write_text(json.dumps(keys), encoding="utf-8")
    return path


def test_a_key_is_identified_by_its_hash_and_a_wrong_one_is_not(tmp_path: Path) -> None:
    ring = KeyRing(write(tmp_path / "keys.json", {"alice": {"sha256": hash_key("a-secret"), "rate_per_s": 2},
                                                  "bob": {"sha256": hash_key("b-secret").upper()}}))
    alice = ring.identify("a-secret")
    assert alice is not None and alice.name == "alice" and alice.spec.rate_per_s == 2
    bob = ring.identify("b-secret")
    assert bob is not None and bob.name == "bob"
    assert ring.identify("a-secreT") is None and ring.identify("") is None


@pytest.mark.parametrize(("content", "needle"), [
    ("not json", "not a valid keys file"),
    ('{"alice": {"sha256": "abc"}}', "alice.sha256"),
    ('{"alice": {"sha256": "' + "0" * 64 + '", "rate": 3}}', "alice.rate"),
    ('{"bad name!": {"sha256": "' + "0" * 64 + '"}}', "bad name!"),
    ("{}", "holds no key"),
])
def test_a_bad_keys_file_says_what_is_wrong(tmp_path: Path, content: str, needle: str) -> None:
    path = tmp_path / "keys.json"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(KeysFileError, match="INKMESH_API_KEYS_FILE") as info:
        KeyRing(path)
    assert needle in str(info.value)


def test_a_missing_file_says_so(tmp_path: Path) -> None:
    with pytest.raises(KeysFileError, match="cannot be read"):
        KeyRing(tmp_path / "absent.json")


def test_reload_takes_the_new_keys_and_keeps_the_old_ones_when_the_file_breaks(tmp_path: Path) -> None:
    path = write(tmp_path / "keys.json", {"alice": {"sha256": hash_key("a")}})
    ring = KeyRing(path)
    write(path, {"bob": {"sha256": hash_key("b")}})
    assert ring.reload() and ring.identify("b") is not None and ring.identify("a") is None
    path.write_text("{broken", encoding="utf-8")
    assert not ring.reload() and ring.identify("b") is not None

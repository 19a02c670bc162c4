"""API keys: the file of key hashes (``INKMESH_API_KEYS_FILE``) and the ring that checks one.

The file is JSON, one member per key, named (the name is the key's mesh space, its rate
limit bucket and what logs show; the key itself is never stored or logged)::

    {"alice": {"sha256": "<64 hex digits: sha256 of the key>", "rate_per_s": 5, "burst": 20,
               "max_concurrent": 4}}

The limits are optional (unset: the service's defaults, see :mod:`service.limits`). A
presented key is hashed and compared with every stored hash in constant time
(:func:`hmac.compare_digest`, no early exit), so timing tells nothing about which bytes
matched. :meth:`KeyRing.reload` re-reads the file (on SIGHUP); a file that no longer
parses keeps the keys in force and logs why.
"""

from __future__ import annotations

import hashlib
import hmac
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, RootModel, StringConstraints, ValidationError

log = logging.getLogger("inkmesh.keys")

KeyName = Annotated[str, StringConstraints(pattern=r"^[A-Za-z0-9._@:-]{1,64}$")]


class KeySpec(BaseModel):
    """One key's entry: its hash and optional limits."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    sha256: str = Field(pattern=r"^[0-9a-fA-F]{64}$", description="sha256 hex digest of the key.")
    rate_per_s: float | None = Field(None, gt=0, description="Requests per second, sustained.")
    burst: int | None = Field(None, ge=1, description="Requests at once above the sustained rate.")
    max_concurrent: int | None = Field(None, ge=1, description="Renders in flight at once.")


class KeysFile(RootModel[dict[KeyName, KeySpec]]):
    pass


class KeysFileError(ValueError):
    """INKMESH_API_KEYS_FILE is missing, not JSON, or not the documented shape."""


@dataclass(frozen=True)
class ApiKey:
    name: str
    spec: KeySpec


def hash_key(key: str) -> str:
    """The sha256 hex digest a keys file stores for ``key``."""
    return hashlib.sha256(key.encode("utf-8")).hexdigest()


def load_keys(path: Path) -> dict[str, KeySpec]:
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise KeysFileError(f"INKMESH_API_KEYS_FILE {str(path)!r} cannot be read: {exc.strerror}") from exc
    try:
        keys = KeysFile.model_validate_json(raw).root
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(str(p) for p in e['loc']) or '(file)'}: {e['msg']}"
                             for e in exc.errors(include_url=False, include_input=False)[:5])
        raise KeysFileError(f"INKMESH_API_KEYS_FILE {str(path)!r} is not a valid keys file "
                            f'({{"<name>": {{"sha256": "<hex>", ...}}}}): {problems}') from exc
    if not keys:
        raise KeysFileError(f"INKMESH_API_KEYS_FILE {str(path)!r} holds no key: nobody could call the API")
    return keys


class KeyRing:
    """The keys in force; :meth:`identify` a presented key, :meth:`reload` the file."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._keys = load_keys(path)

    @property
    def names(self) -> list[str]:
        return sorted(self._keys)

    def identify(self, presented: str) -> ApiKey | None:
        """The key ``presented`` is, or None; every stored hash is compared (constant time)."""
        digest = hash_key(presented).encode()
        found: ApiKey | None = None
        for name, spec in self._keys.items():
            if hmac.compare_digest(digest, spec.sha256.lower().encode()):
                found = ApiKey(name, spec)
        return found

    def reload(self) -> bool:
        """Re-read the file; on failure keep the keys in force (and log). True if reloaded."""
        try:
            self._keys = load_keys(self.path)
        except KeysFileError as exc:
            log.error("API keys not reloaded, the %d in force stay: %s", len(self._keys), exc)
            return False
        log.info("API keys reloaded from %s: %d keys (%s)", self.path, len(self._keys), ", ".join(self.names))
        return True

"""Mesh spaces: with API keys on, each key's meshes live apart (another key's ids are 404).

A space is named by the key's name in ``INKMESH_API_KEYS_FILE``; stores use
:func:`space_dir`, a fixed-length digest of it, as a directory or key prefix, so a name can
hold any character. ``None`` is the one shared space of a service without keys.
"""

from __future__ import annotations

import hashlib


def space_dir(space: str | None) -> str:
    """``""`` for the shared space, else ``k-`` and 32 hex digits of the name's sha256."""
    if space is None:
        return ""
    return "k-" + hashlib.sha256(space.encode("utf-8")).hexdigest()[:32]

"""The README's RenderRequest table is the schema's (regenerate with scripts/request_docs.py --write)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_readme_documents_every_request_field_as_the_schema_does() -> None:
    spec = importlib.util.spec_from_file_location("request_docs", ROOT / "scripts" / "request_docs.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert module.table() in readme, "README table is stale: run scripts/request_docs.py --write"

"""Write the service's OpenAPI document to ``openapi.json`` at the repository root.

    .venv/bin/python scripts/export_openapi.py            # (re)write openapi.json
    .venv/bin/python scripts/export_openapi.py --check    # exit 1 if it is out of date
    .venv/bin/python scripts/export_openapi.py --out F    # write F instead

The document is what ``create_app(Settings(...))`` serves at ``/openapi.json``; nothing in it
depends on the settings, so the embedded defaults are used. The clients in ``clients/`` are
generated from this file (``scripts/gen_clients.sh``); a test fails when it drifts.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from service.app import create_app  # noqa: E402
from service.settings import Settings  # noqa: E402

DEFAULT_OUT = ROOT / "openapi.json"


def openapi_document() -> dict[str, Any]:
    """The OpenAPI document of an app built on the embedded default settings."""
    with tempfile.TemporaryDirectory() as store:
        # the lifespan never runs here: no worker starts and the store stays empty
        document: dict[str, Any] = create_app(Settings(store_dir=Path(store))).openapi()
    return document


def openapi_text() -> str:
    """The document as committed: 2-space indented, keys in generation order, UTF-8."""
    return json.dumps(openapi_document(), indent=2, ensure_ascii=False) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="fail if the file differs instead of writing it")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="where to write (default: openapi.json)")
    args = parser.parse_args(argv)
    text = openapi_text()
    if args.check:
        current = args.out.read_text(encoding="utf-8") if args.out.exists() else ""
        if current != text:
            print(f"{args.out} is out of date: run .venv/bin/python scripts/export_openapi.py", file=sys.stderr)
            return 1
        return 0
    args.out.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())

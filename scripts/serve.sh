#!/usr/bin/env bash
# Starts inkmesh on its embedded defaults (http://127.0.0.1:8000, docs at /docs), installing
# what it needs first. Settings come from INKMESH_* variables; extra arguments go to
# `inkmesh serve` (--host, --port, --workers).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/inkmesh serve "$@"

#!/usr/bin/env bash
# Runs the whole test suite, installing what it needs first. Extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/setup_test.sh
exec .venv/bin/python -m pytest "$@"

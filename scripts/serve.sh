#!/usr/bin/env bash
# Starts inkmesh on its embedded defaults, installing what it needs first.
# Until the HTTP service lands this renders the sample mesh with the CLI.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mesh=../shared/meshes/spot.obj
exec .venv/bin/inkmesh render "$mesh" -o spot.png "$@"

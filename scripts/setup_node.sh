#!/usr/bin/env bash
# Makes sure Node.js 20+ and npm are on PATH (the TypeScript client is generated, built and
# tested with them): installs Debian's nodejs and npm with apt-get when either is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/apt_install.sh
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    apt_install nodejs npm
fi
major=$(node -p 'process.versions.node.split(".")[0]')
if [ "$major" -lt 20 ]; then
    echo "setup_node: Node.js $(node --version) is too old; the TypeScript client needs Node 20 or later" >&2
    exit 1
fi

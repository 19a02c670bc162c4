#!/usr/bin/env bash
# What only the test suite needs, on top of scripts/setup.sh, idempotently: libcairo2 (SVG
# tests rasterise with cairosvg), Node.js 20+ (scripts/setup_node.sh), Debian's Chromium and
# web/'s packages for the browser tests. podman, redis-server and friends are installed by
# the tests that need them (tests/sysdeps.py). Run by test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

source scripts/apt_install.sh
apt_install libcairo2
bash scripts/setup_node.sh

# ---- web front end: Chromium, Node.js and web/'s packages --------------------------------
# The service serves the committed build in web/dist; the tests rebuild it from web/'s
# sources (npm, Vite) to check it is current, and drive Debian's Chromium with
# playwright-core (never a downloaded browser). See README.md, "The web front end".
# Chromium from Debian (never a downloaded browser); Node.js came with setup_node.sh.
[ -x /usr/bin/chromium ] || apt_install chromium
web_stamp=web/node_modules/.inkmesh-installed
if [ ! -f "$web_stamp" ] || [ web/package-lock.json -nt "$web_stamp" ] || [ web/package.json -nt "$web_stamp" ]; then
    echo "setup: installing web/'s packages (npm ci)"
    (cd web && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
    touch "$web_stamp"
fi

#!/usr/bin/env bash
# What only the test suite needs, on top of scripts/setup.sh, idempotently: libcairo2 (SVG
# tests rasterise with cairosvg), Node.js 20+ (scripts/setup_node.sh), Debian's Chromium and
# web/'s packages for the browser tests. podman, redis-server and friends are installed by
# the tests that need them (tests/sysdeps.py). Run by test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

test_missing=()
dpkg-query -W -f='${Status}' libcairo2 2>/dev/null | grep -q "install ok installed" || test_missing+=(libcairo2)
if [ ${#test_missing[@]} -gt 0 ]; then
    test_sudo=""
    [ "$(id -u)" -eq 0 ] || test_sudo="sudo"
    echo "setup_test: installing ${test_missing[*]}"
    $test_sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $test_sudo apt-get install -y -qq --no-install-recommends "${test_missing[@]}"
fi
bash scripts/setup_node.sh

# ---- web front end: Chromium, Node.js and web/'s packages --------------------------------
# The service serves the committed build in web/dist; the tests rebuild it from web/'s
# sources (npm, Vite) to check it is current, and drive Debian's Chromium with
# playwright-core (never a downloaded browser). See README.md, "The web front end".
web_missing=()
[ -x /usr/bin/chromium ] || web_missing+=(chromium)
command -v npm >/dev/null 2>&1 || web_missing+=(nodejs npm)
if [ ${#web_missing[@]} -gt 0 ]; then
    web_sudo=""
    [ "$(id -u)" -eq 0 ] || web_sudo="sudo"
    echo "setup: installing ${web_missing[*]}"
    $web_sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $web_sudo apt-get install -y -qq --no-install-recommends "${web_missing[@]}"
fi
web_stamp=web/node_modules/.inkmesh-installed
if [ ! -f "$web_stamp" ] || [ web/package-lock.json -nt "$web_stamp" ] || [ web/package.json -nt "$web_stamp" ]; then
    echo "setup: installing web/'s packages (npm ci)"
    (cd web && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
    touch "$web_stamp"
fi

#!/usr/bin/env bash
# Installs what the service needs on a fresh Debian/Ubuntu machine, idempotently: the Mesa
# EGL packages (when missing) and a virtualenv in .venv with the package (and its test
# extras, so one venv serves both commands). Run by serve.sh and test.sh; what only the
# tests need (Chromium, Node packages, cairo) is scripts/setup_test.sh's.
set -euo pipefail
cd "$(dirname "$0")/.."

source scripts/apt_install.sh
# libopengl0: glvnd's libOpenGL.so.0, which renderer/gl/raw.py loads for the stencil calls;
# a fresh bookworm does not get it with the four Mesa EGL packages (the image installs it too).
# podman, buildah, runc, debootstrap and redis-server are not installed here: the tests
# that need them install them on first use (tests/sysdeps.py), so serve.sh never pulls them.
apt_packages=(libegl1 libgl1 libgl1-mesa-dri libegl-mesa0 libopengl0)
python_bin=${PYTHON:-python3}
"$python_bin" -c 'import venv, ensurepip' 2>/dev/null || apt_packages+=(python3-venv)
apt_install "${apt_packages[@]}"

if [ ! -x .venv/bin/python ]; then
    echo "setup: creating .venv"
    "$python_bin" -m venv .venv
fi
stamp=.venv/.inkmesh-installed
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
    echo "setup: installing inkmesh and its dependencies into .venv"
    .venv/bin/pip install -q --upgrade pip
    .venv/bin/pip install -q -e ".[test]"
    touch "$stamp"
fi

#!/usr/bin/env bash
# Sets up, builds and runs every test: the README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
QT_QPA_PLATFORM=offscreen ctest --preset release -j"$(nproc)"

#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UndefinedBehaviorSanitizer (the asan preset:
# optimised, with debug info; UB stops the program) and runs every test under it. CI runs this
# after tools/test.sh. LeakSanitizer suppressions: tools/lsan.supp (each one says why).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
cmake --preset asan "${launcher[@]}" >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)"

#!/usr/bin/env bash
# Runs the tests under the sanitizers; CI (.ci/run) runs this after tools/test.sh.
#   asan  every test, built with AddressSanitizer + UBSan + LeakSanitizer (the asan preset:
#         -O1 with line tables (-g1): about a third less compile time than -O2 -g; UB stops the program), in build-asan/
#   tsan  the threaded tests (CTest label `threads`: evaluator pool, evolution, resume, live
#         session, CLI evolve, the studio's evolution and simulation hosts) under
#         ThreadSanitizer (the tsan preset), in build-tsan/
# usage: tools/test-sanitizers.sh [asan] [tsan]      (no argument: both, asan first)
# Each builds only what its tests need (the presets' build targets bebal_tests and
# bebal_threaded_tests: no benchmarks, no fuzzers), reuses its build directory, and uses ccache
# when it is installed. Suppressions: tools/lsan.supp and tools/tsan.supp, each line says why;
# docs/reliability.md "Sanitizers" lists them.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitizers=("$@")
if ((${#sanitizers[@]} == 0)); then sanitizers=(asan tsan); fi
for s in "${sanitizers[@]}"; do
  case $s in
    asan | tsan) ;;
    *) echo "usage: tools/test-sanitizers.sh [asan] [tsan]" >&2; exit 2 ;;
  esac
done
tools/install-deps.sh
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
for s in "${sanitizers[@]}"; do
  start=$SECONDS
  cmake --preset "$s" "${launcher[@]}" >/dev/null
  cmake --build --preset "$s" -j"$(nproc)"
  built=$SECONDS
  ctest --preset "$s" -j"$(nproc)"
  echo "test-sanitizers: $s: built in $((built - start)) s, tested in $((SECONDS - built)) s"
done

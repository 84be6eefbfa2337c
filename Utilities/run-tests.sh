#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: install what is missing, then
#   1. the libFuzzer targets, 60 s each (clang tree, build-fuzz/);
#   2. the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/);
#   3. the VTK module, the tool and their tests against stock VTK 9.1 (build-vtk91/);
#   4. the whole suite: core, VTK pipeline, command line, pvpython, pvbatch under MPI, and
#      the C++ suites under valgrind (build/).
# JITTER_QUICK=1 runs step 4 only; JITTER_FUZZ_SECONDS changes the time per fuzz target.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_BUILD_DIR:-$root/build}"
started=$SECONDS
# Says how long each part took, so that a slow run says where its time went.
timed() {
  local what="$1" from=$SECONDS
  shift
  "$@"
  echo "== $what: $((SECONDS - from)) s (total $((SECONDS - started)) s)"
}
timed "dependencies" bash "$root/Utilities/install-dependencies.sh"
if [ "${JITTER_QUICK:-0}" != 1 ]; then
  timed "fuzzers" bash "$root/Utilities/run-fuzzers.sh" "${JITTER_FUZZ_SECONDS:-60}"
  timed "sanitized suite" bash "$root/Utilities/run-sanitized-tests.sh"
  timed "stock VTK suite" bash "$root/Utilities/run-stock-vtk-tests.sh"
fi
timed "main build" bash "$root/Utilities/build.sh"
cd "$build"
timed "main suite" ctest --output-on-failure --parallel "$(nproc)" --timeout 1800

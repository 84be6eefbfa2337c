#!/usr/bin/env bash
# The whole test suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer
# (in ./build-asan, or $JITTER_ASAN_BUILD_DIR). Any report fails the run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_ASAN_BUILD_DIR:-$root/build-asan}"
JITTER_BUILD_DIR="$build" bash "$root/Utilities/build.sh" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DJITTER_SANITIZE=address,undefined -DJITTER_WARNINGS_AS_ERRORS=OFF
cd "$build"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
ctest --output-on-failure --parallel "$(nproc)" --timeout 1800

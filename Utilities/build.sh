#!/usr/bin/env bash
# Configures and builds the project in ./build (or $JITTER_BUILD_DIR). Safe to re-run:
# only what changed is rebuilt.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_BUILD_DIR:-$root/build}"
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DJITTER_WARNINGS_AS_ERRORS=ON "$@"
fi
cmake --build "$build" --parallel "$(nproc)"

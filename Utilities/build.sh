#!/usr/bin/env bash
# Configures (once) and builds the project in ./build, or in $JITTER_BUILD_DIR. Arguments
# are added to the first configuration, after the defaults, so they can override them
# (the other scripts make their own build trees this way). Safe to re-run: only what
# changed is rebuilt.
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

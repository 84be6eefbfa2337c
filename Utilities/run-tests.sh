#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: install what is missing, build,
# run every test (core, VTK pipeline, command line, pvpython, pvbatch under MPI).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_BUILD_DIR:-$root/build}"
bash "$root/Utilities/install-dependencies.sh"
bash "$root/Utilities/build.sh"
cd "$build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 900

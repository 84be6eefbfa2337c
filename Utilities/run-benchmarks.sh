#!/usr/bin/env bash
# Builds, runs every benchmark and the memory measurement, and rewrites the results table
# of the README (between its benchmark markers). Takes a few minutes and about 6 GB of
# memory; nothing is committed for you.
#
#   bash Utilities/run-benchmarks.sh [extra Google Benchmark options]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_BUILD_DIR:-$root/build}"
bash "$root/Utilities/build.sh"
"$build/bin/jitter-benchmarks" --benchmark_format=console \
  --benchmark_out="$build/benchmarks.json" --benchmark_out_format=json "$@"
python3 "$root/Utilities/benchmark_report.py" "$build" "$root/README.md"

#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (in ./build-fuzz, or $JITTER_FUZZ_BUILD_DIR) and
# runs each one for a bounded time from the committed seed corpus. Fails on any crash, leak,
# sanitizer report or broken invariant.
#
#   bash Utilities/run-fuzzers.sh [SECONDS_PER_TARGET]   (default 60)
#
# New inputs found are kept in the build tree (corpus-<target>/), never in the repository.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-60}"
JITTER_BUILD_DIR="$build" bash "$root/Utilities/build.sh" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DJITTER_WITH_PARAVIEW=OFF -DJITTER_WITH_VTK=OFF -DJITTER_BUILD_TESTING=OFF \
  -DJITTER_BUILD_FUZZERS=ON -DJITTER_WARNINGS_AS_ERRORS=OFF

targets=(fuzz_wide_table fuzz_qualisys_tsv fuzz_trc fuzz_c3d fuzz_toolbox_json fuzz_xlsx fuzz_mat fuzz_any_table fuzz_correction
  fuzz_reinterpolation fuzz_shortest_number fuzz_options)
# One target a core at a time: the same time for each, the whole in a fraction of it.
jobs_at_once="${JITTER_FUZZ_JOBS:-$(nproc)}"
run_target() {
  local target="$1" corpus="$build/corpus-$1"
  mkdir -p "$corpus"
  if "$build/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$build/$target-" \
      -print_final_stats=1 "$corpus" "$root/Testing/Fuzz/corpus/$target" \
      > "$build/$target.log" 2>&1; then
    echo passed > "$build/$target.result"
  else
    echo failed > "$build/$target.result"
  fi
}
echo "== ${#targets[@]} targets, ${seconds}s each, $jobs_at_once at a time"
running=0
for target in "${targets[@]}"; do
  rm -f "$build/$target.result"
  if [ "$running" -ge "$jobs_at_once" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  run_target "$target" &
  running=$((running + 1))
done
wait
failed=0
for target in "${targets[@]}"; do
  if [ "$(cat "$build/$target.result" 2>/dev/null)" != passed ]; then
    echo "FAILED: $target (log: $build/$target.log)"
    tail -n 40 "$build/$target.log"
    failed=$((failed + 1))
  else
    echo -n "== $target: "
    grep -E "^stat::number_of_executed_units|^Done" "$build/$target.log" | tr '\n' ' '
    echo
  fi
done
passed=$(( ${#targets[@]} - failed ))
echo "fuzz: $passed passed, $failed failed"
[ "$failed" -eq 0 ]

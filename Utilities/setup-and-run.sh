#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: install what is missing, build, then
# correct the committed sample recording and print the counts.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_BUILD_DIR:-$root/build}"
bash "$root/Utilities/install-dependencies.sh"
bash "$root/Utilities/build.sh"
input="$root/Testing/Data/sample_recording.tsv"
output="$build/sample_recording_corrected.tsv"
echo "jitter-correct $input -> $output"
"$build/bin/jitter-correct" "$input" "$output"
echo "plugin: $(find "$build" -name JitterCorrection.so -print -quit)"

#!/usr/bin/env bash
# Makes the README's pictures in Documentation/Images from the build in ./build (or
# $JITTER_BUILD_DIR): the line chart and the 3D view (make_pictures.py under pvpython),
# and the ParaView window with the filter's panel, which the GUI test captures.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_BUILD_DIR:-$root/build}"
plugin="$build/lib/paraview-5.11/plugins/JitterCorrection/JitterCorrection.so"
images="$root/Documentation/Images"
xvfb-run -a pvpython "$root/Utilities/make_pictures.py" --plugin "$plugin" --out "$images"
(cd "$build" && ctest -R '^gui\.paraview_window$' --output-on-failure)
cp "$build/Testing/Python/paraview-window.png" "$images/paraview-window.png"
echo "$images/paraview-window.png"

#!/usr/bin/env bash
# Builds the VTK module, the tool and their C++ and command-line tests against Debian's
# stock VTK 9.1, without ParaView, and runs them (in ./build-vtk91, or $JITTER_VTK_BUILD_DIR).
# libvtk9-dev cannot be installed beside python3-paraview, so its packages are unpacked
# into a private prefix inside the build tree instead.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${JITTER_VTK_BUILD_DIR:-$root/build-vtk91}"
prefix="$build/vtk-9.1"
libdir="$prefix/usr/lib/x86_64-linux-gnu"
if [ ! -d "$libdir/cmake/vtk-9.1" ]; then
  mkdir -p "$build/debs" "$prefix"
  packages=(libvtk9-dev libvtk9.1 python3-vtk9 libvtk9-java vtk9)
  if ! (cd "$build/debs" && apt-get download "${packages[@]}"); then
    apt-get update -q # the package lists may be missing on a machine that had all it needed
    (cd "$build/debs" && apt-get download "${packages[@]}")
  fi
  for deb in "$build"/debs/*.deb; do dpkg -x "$deb" "$prefix"; done
fi
# The unpacked libraries are found through LD_LIBRARY_PATH, by the build too: test
# discovery runs the test programs.
export LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
JITTER_BUILD_DIR="$build" bash "$root/Utilities/build.sh" \
  -DJITTER_WITH_PARAVIEW=OFF -DJITTER_BUILD_BENCHMARKS=OFF -DVTK_DIR="$libdir/cmake/vtk-9.1"
cd "$build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 1800 --label-exclude memcheck

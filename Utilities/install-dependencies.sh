#!/usr/bin/env bash
# Installs the Debian 12 packages needed to build and test JitterCorrection.
# Idempotent: packages already present are left alone, and apt is only asked
# for what is missing.
set -euo pipefail

# ParaView 5.11's CMake package config references the -dev packages of every
# third-party library its bundled VTK was built against, so configuring a
# plugin needs them even though the plugin itself does not link them.
packages=(
  build-essential cmake ninja-build pkg-config python3
  clang-14 libclang-rt-14-dev valgrind
  paraview paraview-dev python3-paraview
  libgtest-dev libgmock-dev libbenchmark-dev
  qtbase5-dev libqt5svg5-dev qttools5-dev libqt5x11extras5-dev libqt5opengl5-dev
  libqt5xmlpatterns5-dev qtxmlpatterns5-dev-tools qtmultimedia5-dev libqt5webkit5-dev
  libutfcpp-dev libdouble-conversion-dev libeigen3-dev libexpat1-dev zlib1g-dev liblz4-dev liblzma-dev
  libfreetype6-dev libpng-dev libjpeg-dev libtiff-dev libxml2-dev libjsoncpp-dev libgl2ps-dev libglew-dev
  libgl1-mesa-dev libgl-dev libglu1-mesa-dev libx11-dev libxt-dev libxft-dev libxss-dev x11proto-core-dev
  libhdf5-mpi-dev libnetcdf-dev libnetcdf-cxx-legacy-dev libgdal-dev libproj-dev libpq-dev
  default-libmysqlclient-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libtheora-dev libtbb-dev
  libpython3-dev mpi-default-dev mpi-default-bin tcl-dev tk-dev
  nlohmann-json3-dev libsimdjson-dev libzip-dev libmatio-dev libfmt-dev
  python3-numpy python3-scipy python3-openpyxl
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-dependencies: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

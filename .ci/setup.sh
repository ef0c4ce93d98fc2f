#!/usr/bin/env bash
# Installs what MetricAlign needs on a fresh Debian 12 machine (idempotent; root or sudo).
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  paraview paraview-dev python3-paraview libeigen3-dev
  qtbase5-dev qttools5-dev libqt5x11extras5-dev libqt5svg5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools
  libboost-dev libexpat1-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libswresample-dev libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev libhdf5-dev libjpeg-dev
  liblz4-dev liblzma-dev libxml2-dev mpi-default-dev libnetcdf-dev libogg-dev libtheora-dev
  libgl-dev libpng-dev libpython3-dev libtiff-dev libx11-dev libxt-dev zlib1g-dev
  libdouble-conversion-dev libutfcpp-dev python3-mpi4py
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-numpy xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build and test.
# Idempotent: re-running it only refreshes the package lists.
# The package set is the one verified in BUILD-NOTES: paraview-dev alone does
# not configure, because ParaView's CMake config asks for Qt5, HDF5 and codec
# development files that the package does not depend on.
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then exec sudo -E bash "$0" "$@"; fi
  echo "setup-debian.sh: must run as root (or with sudo)" >&2; exit 1
fi
export DEBIAN_FRONTEND=noninteractive
packages=(
  # build tools
  cmake ninja-build g++ gcc make
  # compiler cache: scripts/build.sh and scripts/check-sanitizers.sh use it when present
  ccache
  # the stack
  paraview-dev python3-paraview libtet1.5-dev tetgen libeigen3-dev liblbfgspp-dev
  # surface repair (odtRepairSurface.h): CGAL's PMP repair and 3D alpha wrap,
  # header-only, with GMP and MPFR for its exact predicates
  libcgal-dev libgmp-dev libmpfr-dev
  # what ParaView's CMake config needs to configure
  libutfcpp-dev qtbase5-dev libqt5opengl5-dev qttools5-dev libqt5x11extras5-dev libqt5svg5-dev
  qtxmlpatterns5-dev-tools libhdf5-openmpi-dev libogg-dev libtheora-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libgdal-dev
  libgl2ps-dev libglew-dev libjpeg-dev liblz4-dev liblzma-dev libxml2-dev
  libnetcdf-dev libpng-dev libtiff-dev libx11-dev libdouble-conversion-dev
  libexpat1-dev libfreetype-dev libboost-dev libxt-dev libgl-dev
  # headless runs of pvbatch/paraview, plots for the benchmarks
  xvfb python3-numpy python3-matplotlib
  # the benchmarks' peak memory of a child (GNU time: Testing/Benchmarks/graded_example.py)
  time
  # the GUI tests' checks read ParaView's own Qt widgets (gui.*)
  python3-pyqt5
  # round trips of the FEM output formats (cli.formats): meshio (+ netCDF4
  # for Exodus), Gmsh; venv + pip install meshio's PyPI release for the test
  python3-meshio python3-netcdf4 gmsh python3-gmsh python3-venv python3-pip
  # MPI runs of pvbatch (pv.mpi)
  openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian.sh: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "setup-debian.sh: installing ${#missing[@]} packages: ${missing[*]}"
apt-get update -q
apt-get install -y -q "${missing[@]}"

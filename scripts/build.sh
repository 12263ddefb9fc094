#!/usr/bin/env bash
# Configures and builds the project (Release, Ninja) into ./build (or $1).
# ccache, when installed (scripts/setup-debian.sh installs it), caches the
# compilations: a rebuild of an unchanged tree, or of a second clone, costs
# seconds instead of minutes (CCACHE_BASEDIR makes its keys relative paths).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$here")}
fi
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build "$build" -j "$(nproc)"

#!/usr/bin/env bash
# Sets up (Debian packages, needs root or sudo), builds and runs the whole
# test suite: core tests, VTK filter tests, FEM tests, pvbatch/GUI plugin tests
# and odtmesh tests.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/setup-debian.sh"
bash "$here/scripts/build.sh" "$here/build"
ctest --test-dir "$here/build" --output-on-failure -j 2

#!/usr/bin/env bash
# Builds the core and VTK tiers and odtmesh with AddressSanitizer and
# UndefinedBehaviorSanitizer in their own build directory (default
# ./build-sanitizers, or $1), then runs, under both:
#   - the core tests (core.*) and the VTK filter tests (vtk.*);
#   - odtmesh on every surface of Data/;
#   - the fuzz corpus (fuzz.*: about a hundred nasty inputs).
# Any sanitizer report fails the run: UBSan halts on the first error, ASan
# and LeakSanitizer exit non-zero. The only suppressions are leaks inside
# VTK, by name, in scripts/sanitizers.supp (see its comments).
# TetGen (Debian's libtet) is not instrumented; its calls run in a child
# process (odtTetGenCall.h), whose leaks die with it.
# Run after the normal build (the packages are installed by
# scripts/setup-debian.sh); .ci/run runs it after the test suite.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build-sanitizers"}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
start=$(date +%s)
# -O0 -g1: line tables for the reports; compiling the instrumented Eigen
# code is what costs (measured on odtSurfaceRemesher.cxx: -O1 -g1 133 s,
# -O0 54 s, the Release build's -O3 33 s, on the loaded 2-core machine);
# the run time is TetGen's, which is not instrumented.
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O0 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O0 -g1" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
# The tests of the two tiers are targets of the same names.
targets=$(ctest --test-dir "$build" -N -R '^(core|vtk)\.' | sed -n 's/^ *Test *#[0-9]*: \(core\|vtk\)\.//p')
cmake --build "$build" --target odtmesh $targets -j "$(nproc)"
built=$(date +%s)

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$here/scripts/sanitizers.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# ParaView's VTK is not built with the sanitizers: ASan must come first in
# the library list of every process (odtmesh and the tests are linked with
# it; python3 running the fuzz corpus is not, and only starts odtmesh).
ctest --test-dir "$build" -R '^(core|vtk|fuzz)\.' -j 2 --output-on-failure --timeout 1800

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for surface in "$here"/Data/*.vtp; do
  name=$(basename "$surface" .vtp)
  echo "odtmesh $name"
  "$build/bin/odtmesh" "$surface" --points 300 --optimizer lbfgs --max-iterations 20 -o "$tmp/$name.vtu" >/dev/null
done
end=$(date +%s)
echo "check-sanitizers.sh: build $((built - start)) s, tests and runs $((end - built)) s: no sanitizer report"

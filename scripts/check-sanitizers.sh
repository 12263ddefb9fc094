#!/usr/bin/env bash
# The sanitizer tier of CI (.ci/run runs it after scripts/run-tests.sh).
# Builds the core and VTK tiers and odtmesh with AddressSanitizer and
# UndefinedBehaviorSanitizer in their own build directory (default
# ./build-sanitizers, or $1), then runs, under both:
#   - the core tests (core.*) and the VTK filter tests (vtk.*);
#   - the reduced fuzz corpus (Testing/Fuzz/: the hostile named cases and
#     the broken surfaces, without the coordinate-noise cases);
#   - odtmesh on every surface of Data/.
# Any sanitizer report fails the run: UBSan halts on the first error
# (-fno-sanitize-recover=undefined), ASan and LeakSanitizer exit non-zero,
# and run_corpus.py fails a case whose stderr holds a report. The only
# suppressions are third-party leaks, by name, in scripts/sanitizers.supp
# (each entry says why). TetGen (Debian's libtet) is not instrumented; its
# calls run in a forked child (odtTetGenCall.h) that ends with _exit.
# Sets up the packages first (scripts/setup-debian.sh; nothing to do when
# run-tests.sh has just run it, as in .ci/run).
# Prints the time of each part; docs/testing.md has the measured figures.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build-sanitizers"}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$here")}
  # -g1 puts the build directory into the objects, which ccache would hash:
  # without this a second clone (or CI after a session) would miss.
  export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
fi
bash "$here/scripts/setup-debian.sh"
start=$(date +%s)
# -O1 -g1, asserts on (no NDEBUG): line tables for the reports. -O1 rather
# than -O0: the instrumented Eigen code runs several times faster, which
# outweighs the longer compile (measured: docs/testing.md, "Sanitizers").
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DODT_SANITIZE_CGAL_BRIDGE=OFF >/dev/null
# Only what the tiers need: the tests are targets of the same names.
targets=$(ctest --test-dir "$build" -N -R '^(core|vtk)\.' | sed -n 's/^ *Test *#[0-9]*: \(core\|vtk\)\.//p')
cmake --build "$build" --target odtmesh $targets -j 2
built=$(date +%s)

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$here/scripts/sanitizers.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# ParaView's VTK is not built with the sanitizers: ASan must come first in
# the library list of every process (odtmesh and the tests are linked with
# it; python3 running the fuzz corpus is not, and only starts odtmesh).
# ODT_TEST_REDUCED: the heavy tests run every check on fewer points, seeds
# and iterations (odtTestCheck.h, Reduced()); under the sanitizers they took
# 5,500 s of CPU at their full sizes, beyond CI's 45 minutes.
ODT_TEST_REDUCED=1 ctest --test-dir "$build" -R '^(core|vtk)\.' -j 2 --output-on-failure --timeout 1800
tested=$(date +%s)

corpus="$build/Testing/Fuzz/corpus"
/usr/bin/python3 "$here/Testing/Fuzz/generate_corpus.py" --data "$here/Data" --out "$corpus" >/dev/null
# Every case at a small size unless it sets its own (--default-args): the
# hostile files, the parsers and the repair are what the sanitizers are for.
# Left out: the coordinate-noise cases (the same parsers and repair as their
# noise-free twins), and stretched_1e6_remeshed (the slowest remeshed case,
# 20 s in Release; the kept-boundary twin and the other remeshed cases run
# the same code).
/usr/bin/python3 "$here/Testing/Fuzz/run_corpus.py" --odtmesh "$build/bin/odtmesh" --corpus "$corpus" \
  --timeout 600 --jobs 2 --skip _noise_ --skip stretched_1e6_remeshed \
  --default-args "--points 60 --optimizer lbfgs --max-iterations 10" | tail -n 1
fuzzed=$(date +%s)

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for surface in "$here"/Data/*.vtp; do
  name=$(basename "$surface" .vtp)
  "$build/bin/odtmesh" "$surface" --quiet --points 300 --optimizer lbfgs --max-iterations 20 -o "$tmp/$name.vtu" >/dev/null
done
end=$(date +%s)
echo "check-sanitizers.sh: build $((built - start)) s, core and vtk tests $((tested - built)) s," \
  "fuzz corpus $((fuzzed - tested)) s, odtmesh on Data/ $((end - fuzzed)) s: no sanitizer report"

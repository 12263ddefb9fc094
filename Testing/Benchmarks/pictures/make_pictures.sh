#!/usr/bin/env bash
# Make the README pictures in docs/images/:
#   cube_odt.png  cube_tetgen.png  cube_histograms.png  cube_convergence.png
#   lshape_odt.png  lshape_tetgen.png  lshape_histograms.png
#
#   bash Testing/Benchmarks/pictures/make_pictures.sh
#
# Meshes Data/cube.vtp (odtmesh --keep-boundary --points 6607 --seed 0: 9009 vertices, global
# ODT with its default sliver perturbation, ~1 min) and Data/lshape.vtp
# (--points 3000, ~40 s), then TetGen's quality mesher (tetgen -pq1.414a<V>)
# on the same surfaces, with V searched so that TetGen's vertex count is close
# to ours; renders them (render_mesh.py, pvbatch; an Xvfb is started when
# there is no DISPLAY), plots the quality histograms (histograms.py) and the
# cube's convergence history (plot_convergence.py), and prints the mesh sizes
# and qualities. Everything runs one step at a time (one mesher at a time).
#
# Meshes, histories and logs go to a temporary directory, removed at the end,
# never into the source tree. Environment:
#   BUILD_DIR  the build tree (default: <repo>/build), for bin/odtmesh
#   OUT_DIR    where the images go (default: <repo>/docs/images)
#   WORK_DIR   keep the meshes/histories/logs there instead of a temp dir
#   REUSE=1    with WORK_DIR: do not re-mesh when a mesh is already there
#   PYTHON     python with vtkmodules, numpy, matplotlib (default /usr/bin/python3)
#   PVBATCH    ParaView's pvbatch (default: pvbatch)
# Needs: odtmesh (built), tetgen (Debian package tetgen), pvbatch
# (python3-paraview), xvfb when there is no display, python3-matplotlib,
# python3-pil (optional: smaller PNGs).
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
OUT_DIR="${OUT_DIR:-$ROOT/docs/images}"
PYTHON="${PYTHON:-/usr/bin/python3}"
PVBATCH="${PVBATCH:-pvbatch}"
ODTMESH="$BUILD_DIR/bin/odtmesh"
DATA="$ROOT/Data"

die() { echo "make_pictures: $*" >&2; exit 1; }
[ -x "$ODTMESH" ] || die "no $ODTMESH: build the project first (scripts/build.sh)"
command -v tetgen >/dev/null || die "no tetgen program (Debian package tetgen)"
command -v "$PVBATCH" >/dev/null || die "no $PVBATCH (Debian package python3-paraview)"
"$PYTHON" -c "import vtkmodules, numpy, matplotlib" 2>/dev/null \
  || die "$PYTHON lacks vtkmodules/numpy/matplotlib (use Debian's /usr/bin/python3)"

if [ -n "${WORK_DIR:-}" ]; then
  mkdir -p "$WORK_DIR"
  WORK="$(cd "$WORK_DIR" && pwd)"
else
  WORK="$(mktemp -d "${TMPDIR:-/tmp}/odt_pictures.XXXXXX")"
  trap 'rm -rf "$WORK"' EXIT
fi
mkdir -p "$OUT_DIR"
echo "make_pictures: work directory $WORK, images into $OUT_DIR"

have() { [ "${REUSE:-0}" = 1 ] && [ -s "$1" ]; }

# odtmesh SHAPE POINTS: $WORK/SHAPE_odt.vtu, .csv, .log
run_odt() {
  local shape=$1 points=$2
  if have "$WORK/${shape}_odt.vtu"; then
    echo "== $shape: reusing $WORK/${shape}_odt.vtu"
    return
  fi
  # The input's boundary kept, as in the pictures' captions (9009 vertices
  # on the cube: its 2402 boundary vertices plus 6607).
  echo "== $shape: odtmesh --keep-boundary --points $points --seed 0 (global ODT, sliver perturbation on)"
  "$ODTMESH" "$DATA/$shape.vtp" --keep-boundary --points "$points" --seed 0 \
    --history "$WORK/${shape}_odt.csv" -o "$WORK/${shape}_odt.vtu" > "$WORK/${shape}_odt.log"
  grep -E "^(output|optimizer|iterations|radius ratio|dihedral angles|meshing time)" \
    "$WORK/${shape}_odt.log" | sed 's/^/   /'
}

# vertex count of a .vtu (points used by tets)
vertices() {
  "$PYTHON" "$HERE/mesh_tools.py" stats "$1" | awk '{print $2}'
}

# tetgen SHAPE TARGET: $WORK/SHAPE_tetgen.vtu, switches in $WORK/SHAPE_tetgen.switches
run_tetgen() {
  local shape=$1 target=$2
  if have "$WORK/${shape}_tetgen.vtu" && [ -s "$WORK/${shape}_tetgen.switches" ]; then
    echo "== $shape: reusing $WORK/${shape}_tetgen.vtu"
    return
  fi
  echo "== $shape: TetGen quality mesh, about $target vertices"
  "$PYTHON" "$HERE/mesh_tools.py" tetgen "$DATA/$shape.vtp" "$WORK/${shape}_tetgen.vtu" \
    --target-vertices "$target" | tee "$WORK/${shape}_tetgen.log"
  sed -n 's/^  chosen: tetgen \([^ ]*\) .*/\1/p' "$WORK/${shape}_tetgen.log" > "$WORK/${shape}_tetgen.switches"
}

render() {  # MESH OUT TITLE [render_mesh options]
  local mesh=$1 out=$2 title=$3
  shift 3
  "$PVBATCH" "$HERE/render_mesh.py" "$mesh" "$out" --title "$title" "$@" > "$WORK/render.log" 2>&1 \
    || { cat "$WORK/render.log" >&2; die "rendering $out failed"; }
  grep "render_mesh: wrote" "$WORK/render.log" | sed 's/^/   /'
}

# ---- cube
run_odt cube 6607
CUBE_N=$(vertices "$WORK/cube_odt.vtu")
run_tetgen cube "$CUBE_N"
# ---- L-shape
run_odt lshape 3000
LSHAPE_N=$(vertices "$WORK/lshape_odt.vtu")
run_tetgen lshape "$LSHAPE_N"

CUBE_SW=$(cat "$WORK/cube_tetgen.switches")
LSHAPE_SW=$(cat "$WORK/lshape_tetgen.switches")

echo "== rendering"
render "$WORK/cube_odt.vtu" "$OUT_DIR/cube_odt.png" "Cube: global ODT (odtmesh --points 6607)"
render "$WORK/cube_tetgen.vtu" "$OUT_DIR/cube_tetgen.png" "Cube: TetGen $CUBE_SW"
# the L-shape is seen from the +x +y side, so that its notch faces the viewer
render "$WORK/lshape_odt.vtu" "$OUT_DIR/lshape_odt.png" "L-shape: global ODT (odtmesh --points 3000)" \
  --view 1.45 1 0.9
render "$WORK/lshape_tetgen.vtu" "$OUT_DIR/lshape_tetgen.png" "L-shape: TetGen $LSHAPE_SW" \
  --view 1.45 1 0.9

echo "== plots"
"$PYTHON" "$HERE/histograms.py" --out "$OUT_DIR/cube_histograms.png" \
  --title "Cube (Data/cube.vtp): ODT $CUBE_N vertices, TetGen $CUBE_SW $(vertices "$WORK/cube_tetgen.vtu") vertices" \
  "ODT (global)=$WORK/cube_odt.vtu" "TetGen -pq1.414=$WORK/cube_tetgen.vtu" | sed 's/^/   /'
"$PYTHON" "$HERE/histograms.py" --out "$OUT_DIR/lshape_histograms.png" \
  --title "L-shape (Data/lshape.vtp): ODT $LSHAPE_N vertices, TetGen $LSHAPE_SW $(vertices "$WORK/lshape_tetgen.vtu") vertices" \
  "ODT (global)=$WORK/lshape_odt.vtu" "TetGen -pq1.414=$WORK/lshape_tetgen.vtu" | sed 's/^/   /'
"$PYTHON" "$HERE/plot_convergence.py" "$WORK/cube_odt.csv" --out "$OUT_DIR/cube_convergence.png" \
  --title "Cube, global ODT (odtmesh --points 6607 --seed 0): convergence" | sed 's/^/   /'

echo "== mesh sizes and qualities (computed from the points; radius ratio = 3r/R)"
"$PYTHON" "$HERE/mesh_tools.py" stats --markdown \
  "cube, ODT (global)=$WORK/cube_odt.vtu" "cube, TetGen $CUBE_SW=$WORK/cube_tetgen.vtu" \
  "L-shape, ODT (global)=$WORK/lshape_odt.vtu" "L-shape, TetGen $LSHAPE_SW=$WORK/lshape_tetgen.vtu"

echo "== images"
for f in cube_odt cube_tetgen cube_histograms cube_convergence lshape_odt lshape_tetgen lshape_histograms; do
  printf '   %-24s %4d KB\n' "$f.png" $(( $(stat -c %s "$OUT_DIR/$f.png") / 1024 ))
done

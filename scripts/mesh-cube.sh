#!/usr/bin/env bash
# The main job: sets up, builds, and meshes the paper's cube (-1,1)^3 from
# Data/ with 9009 vertices in total by global ODT (its 2402 boundary vertices
# kept, as in the paper's Table 1, plus 6607 inside), writing cube.vtu
# (readable in ParaView) and the convergence history cube_history.csv.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/setup-debian.sh"
bash "$here/scripts/build.sh" "$here/build"
"$here/build/bin/odtmesh" "$here/Data/cube.vtp" --keep-boundary --points 6607 --seed 0 \
  --history "$here/cube_history.csv" -o "$here/cube.vtu"

#!/usr/bin/env bash
# The main job: sets up, builds, and meshes the paper's cube (-1,1)^3 from
# Data/ with 9009 vertices in total by global ODT, writing cube.vtu (readable
# in ParaView) and the convergence history cube_history.csv.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/setup-debian.sh"
bash "$here/scripts/build.sh" "$here/build"
"$here/build/bin/odtmesh" "$here/Data/cube.vtp" --points 6607 --seed 0 \
  --history "$here/cube_history.csv" -o "$here/cube.vtu"

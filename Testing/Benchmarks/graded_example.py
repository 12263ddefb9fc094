#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The README's graded example (issue 29, item 2) against the uniform cube, in one run.

    /usr/bin/python3 Testing/Benchmarks/graded_example.py [--odtmesh build/bin/odtmesh] [--data Data] [--repeat 1]

Runs odtmesh on Data/cube.vtp with the paper's Figure 8 density grid
(Data/cube_fig8_density.vti), 4000 interior points, seed 1, every other
option at its default:
- the density as given (--density-gradation 0), uncapped;
- the default gradation bound (0.4), uncapped;
- the default bound with a cap, --max-edge-length 0.3;
- the density as given with the same cap;
then the uniform cube at its defaults (8000 interior points, the README's
CLI example), the peer of the time per vertex. Prints one Markdown table:
vertices (boundary), mean radius ratio, dihedral range, tets outside
[30°, 135°], wall time, peak memory (GNU time's maximum resident size),
and the time per vertex over the uniform cube's. Runs one odtmesh at a time.
"""
import argparse
import os
import sys
import tempfile

from odtmesh_run import grab, mesh_summary, timed_odtmesh


def run(odtmesh, args, out):
    r = timed_odtmesh(odtmesh, args, out)
    text = r["text"]
    r.update(mesh_summary(text))
    r.update({
        "boundary": grab(text, r"boundary\s+(\d+) vertices", int, 0),
        "outside": grab(text, r"targets \[30°, 135°\]: (\d+) tets outside", int, -1),
    })
    return r


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--odtmesh", default=os.path.join(repo, "build", "bin", "odtmesh"))
    parser.add_argument("--data", default=os.path.join(repo, "Data"))
    parser.add_argument("--repeat", type=int, default=1, help="runs of each case (the fastest is kept)")
    args = parser.parse_args()
    cube = os.path.join(args.data, "cube.vtp")
    grid = os.path.join(args.data, "cube_fig8_density.vti")
    graded = [cube, "--density", grid, "--points", "4000", "--seed", "1"]
    cases = [
        ("Figure 8, density as given (--density-gradation 0)", graded + ["--density-gradation", "0"]),
        ("Figure 8, gradation 0.4 (default)", graded),
        ("Figure 8, gradation 0.4, --max-edge-length 0.3", graded + ["--max-edge-length", "0.3"]),
        ("Figure 8, density as given, --max-edge-length 0.3", graded + ["--density-gradation", "0",
                                                                       "--max-edge-length", "0.3"]),
        ("uniform cube, 8000 points (the peer)", [cube, "--points", "8000"]),
    ]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, a in cases:
            best = None
            for _ in range(max(1, args.repeat)):
                r = run(args.odtmesh, a, os.path.join(tmp, "mesh.vtu"))
                best = r if best is None or r["seconds"] < best["seconds"] else best
            rows.append((name, best))
            print("ran: %s (%.1f s)" % (name, best["seconds"]), file=sys.stderr)
    peer = rows[-1][1]
    peer_per_vertex = peer["seconds"] / max(1, peer["vertices"])
    print("| case | vertices (boundary) | mean radius ratio | dihedral angles | outside [30°, 135°] | time (s) "
          "| peak MB | time per vertex / uniform cube's | exit |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, r in rows:
        per_vertex = r["seconds"] / max(1, r["vertices"]) / peer_per_vertex
        print("| %s | %d (%d) | %s | %s–%s° | %d | %.1f | %.0f | %.2f | %d |" % (
            name, r["vertices"], r["boundary"], "%.4f" % r["rr"] if r["rr"] else "-",
            r["min"], r["max"], r["outside"], r["seconds"], r["peak_mb"], per_vertex, r["status"]))


if __name__ == "__main__":
    main()

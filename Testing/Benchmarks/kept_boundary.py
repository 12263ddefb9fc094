#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Kept against remeshed boundaries (issue 30): time, evaluations and full rebuilds per surface.

    /usr/bin/python3 Testing/Benchmarks/kept_boundary.py [--odtmesh build/bin/odtmesh]
        [--points 8000] [--timeout 300] [SURFACE ...]

Runs odtmesh on each surface (default: every closed surface of Data/ and
of ../shared/data/) twice, with --keep-boundary and with the default
remeshed boundary, at --points interior points and seed 2, every other
option at its default, one run at a time; first Data/cube.vtp the same way
(remeshed), the peer of the time per vertex. Prints one
Markdown table: vertices, wall time, peak memory (GNU time's maximum
resident size), triangulations (energy evaluations and single moves),
full rebuilds (and how many of them were forced: a failed local repair or
relocation given up, against those chosen because a rebuild is cheaper
than relocating many inverted vertices), local TetGen re-triangulations,
the time per vertex over the cube's, and the quality (mean radius ratio,
dihedral range). A run past --timeout seconds is reported as such.
"""
import argparse
import os
import sys

from odtmesh_run import grab, mesh_summary, timed_odtmesh


def run(odtmesh, surface, args, out, timeout):
    r = timed_odtmesh(odtmesh, [surface] + args, out, timeout)
    text = r["text"]
    r.update(mesh_summary(text))
    r.update({
        "calls": grab(text, r"triangulations\s+(\d+),", int, 0),
        "rebuilds": grab(text, r"triangulations\s+\d+, (\d+) full rebuilds", int, 0),
        "many": grab(text, r"many inversions (\d+)", int, 0),
        "failed": grab(text, r"failed repair (\d+)", int, 0),
        "scratch": grab(text, r"given up (\d+)", int, 0),
        "regions": grab(text, r"(\d+) local re-triangulations", int, 0),
    })
    return r


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--odtmesh", default=os.path.join(repo, "build", "bin", "odtmesh"))
    parser.add_argument("--points", type=int, default=8000)
    parser.add_argument("--timeout", type=float, default=300.0)
    parser.add_argument("surfaces", nargs="*")
    a = parser.parse_args()
    surfaces = a.surfaces
    if not surfaces:
        data = os.path.join(repo, "Data")
        shared = os.path.join(repo, "..", "shared", "data") # ../shared/data/ next to the clone
        surfaces = [os.path.join(data, f) for f in ("cube.vtp", "lshape.vtp", "torus.vtp", "sphere.vtp")
                    if os.path.exists(os.path.join(data, f))]
        surfaces += [os.path.join(shared, f) for f in ("hand.vtp", "femur.vtp")
                     if os.path.exists(os.path.join(shared, f))]
    out = os.path.join("/tmp", "odt_kept_boundary_%d.vtu" % os.getpid())
    cube = run(a.odtmesh, os.path.join(repo, "Data", "cube.vtp"), ["--points", str(a.points), "--seed", "2"], out,
               a.timeout)
    per_vertex = cube["seconds"] / max(1, cube["vertices"])
    print("Peer: Data/cube.vtp, remeshed, %d points: %d vertices in %.2f s, %.3f ms per vertex\n"
          % (a.points, cube["vertices"], cube["seconds"], 1e3 * per_vertex))
    print("| surface | boundary | vertices | time (s) | peak (MB) | triangulations | full rebuilds "
          "(forced) | local re-triangulations | time/vertex ÷ cube's | mean radius ratio | dihedral range |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for surface in surfaces:
        for mode, args in (("kept", ["--keep-boundary"]), ("remeshed", [])):
            r = run(a.odtmesh, surface, args + ["--points", str(a.points), "--seed", "2"], out, a.timeout)
            name = os.path.relpath(surface, repo) if surface.startswith(repo) else os.path.basename(surface)
            if r["status"] == "timeout":
                print("| %s | %s | no result in %.0f s | | | | | | | | |" % (name, mode, a.timeout))
                continue
            if r["status"] != 0 and not r["vertices"]:
                print("| %s | %s | failed (exit %s) | | | | | | | | |" % (name, mode, r["status"]))
                continue
            ratio = r["seconds"] / max(1, r["vertices"]) / per_vertex
            print("| %s | %s | %d | %.1f | %.0f | %d | %d (%d) | %d | %.2f | %.3f | %.2f°–%.2f° |"
                  % (name, mode, r["vertices"], r["seconds"], r["peak_mb"], r["calls"], r["rebuilds"],
                     r["failed"] + r["scratch"], r["regions"], ratio, r["rr"] or 0.0, r["min"] or 0.0,
                     r["max"] or 0.0))
            sys.stdout.flush()
    for f in (out, out + ".rss"):
        if os.path.exists(f):
            os.remove(f)


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: BSD-3-Clause
"""What a new user gets from ODT Mesher with its default settings (issue 12).

    pvbatch Testing/Benchmarks/default_quality.py --plugin build/lib/paraview-plugins/ODTMesh/ODTMesh.so \\
        [--data Data] [--shared ../shared/data] [--only NAME[,NAME...]] [--modes default,kept] \\
        [--seeds 0[,1,...]] [--csv OUT.csv] [--save-part DIR]

Meshes, in the default mode (boundary remeshed) and in kept-boundary mode
(RemeshBoundary off), every other property at its default (global ODT,
1000 interior points, sliver perturbation at 15°):
- ParaView's Box, Cylinder, Cone and Sphere sources at their default
  resolutions, through Triangulate and Clean, as a user would;
- every surface of Data/;
- ../shared/data/femur.vtp and hand.vtp (scans);
- "cad_hub": a CAD-like part made here: a flanged hub with a through hole
  (a surface of revolution: flange r = 1, hub r = 0.45, hole r = 0.2),
  tessellated as CAD exporters do: 48 segments, every face a single strip of
  long thin triangles between two rims, 90° sharp edges at every rim, genus 1.

Prints one Markdown table (and writes the CSV) with, per surface and mode:
vertices, tets, min and max dihedral angle, average radius ratio, tets below
10°, tets with a free vertex below 15° (SliversBelowBound − LockedSlivers),
locked slivers, the time of the filter, and the time of one vtkDelaunay3D of
the same points in the same process (the peer: timings on a shared machine
are noisy, the ratio less so). The targets of issue 12: no tet with a free
vertex below 15°, average radius ratio >= 0.87. A run that fails is reported
with its error message; a default run whose remeshing failed (the mesher
then keeps the input triangles, with a warning) is marked. With --seeds,
each surface is meshed once per RandomSeed (a seed column is added, and a
line per mode says on how many runs the targets were met): the filter's
default seed is 0, and a user who changes it should get the same quality.
Runs one mesher at a time.
"""
import argparse
import csv
import math
import os
import sys
import time

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def parse_args():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", required=True, help="path of ODTMesh.so")
    p.add_argument("--data", default=os.path.join(repo, "Data"), help="the project's Data directory")
    p.add_argument("--shared", default=os.path.join(os.path.dirname(repo), "shared", "data"),
                   help="directory with femur.vtp and hand.vtp (default ../shared/data)")
    p.add_argument("--only", default="", help="comma-separated surface names to run (default: all)")
    p.add_argument("--modes", default="default,kept", help="default, kept or both (default: both)")
    p.add_argument("--seeds", default="0",
                   help="comma-separated random seeds; each surface is meshed once per seed (default 0, the "
                        "filter's default)")
    p.add_argument("--csv", default="", help="also write the table as CSV")
    p.add_argument("--save-part", default="", help="write cad_hub.vtp into this directory")
    return p.parse_args()


def cad_hub(segments=48):
    """The flanged hub with a through hole, CAD-tessellated (see the module docstring)."""
    # Profile (r, z), counter-clockwise around the solid's cross-section.
    profile = [(0.2, 0.0), (1.0, 0.0), (1.0, 0.25), (0.45, 0.25), (0.45, 1.0), (0.2, 1.0)]
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for r, z in profile:
        for i in range(segments):
            a = 2.0 * math.pi * i / segments
            points.InsertNextPoint(r * math.cos(a), r * math.sin(a), z)
    polys = vtkCellArray()
    n = len(profile)
    for k in range(n):
        ring, next_ring = k * segments, ((k + 1) % n) * segments
        for i in range(segments):
            j = (i + 1) % segments
            # One strip per face between two consecutive rims: thin triangles.
            polys.InsertNextCell(3, [ring + i, next_ring + i, next_ring + j])
            polys.InsertNextCell(3, [ring + i, next_ring + j, ring + j])
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(polys)
    return surface


def surfaces(args):
    """(name, proxy) pairs in the order of the table."""
    out = []
    for name, source in (("ParaView Box", Box), ("ParaView Cylinder", Cylinder), ("ParaView Cone", Cone),
                         ("ParaView Sphere", Sphere)):
        out.append((name, Clean(Input=Triangulate(Input=source()))))
    for f in sorted(os.listdir(args.data)):
        if f.endswith(".vtp"):
            out.append(("Data/" + f, XMLPolyDataReader(FileName=[os.path.join(args.data, f)])))
    for f in ("femur.vtp", "hand.vtp"):
        path = os.path.join(args.shared, f)
        if os.path.exists(path):
            out.append(("../shared/data/" + f, XMLPolyDataReader(FileName=[path])))
        else:
            print("(skipped: %s not found)" % path, file=sys.stderr)
    hub = cad_hub()
    if args.save_part:
        os.makedirs(args.save_part, exist_ok=True)
        w = vtkXMLPolyDataWriter()
        w.SetDataModeToBinary()
        w.SetFileName(os.path.join(args.save_part, "cad_hub.vtp"))
        w.SetInputData(hub)
        w.Write()
    producer = PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(hub)
    out.append(("cad_hub (CAD-like, made here)", producer))
    if args.only:
        wanted = [w.strip() for w in args.only.split(",") if w.strip()]
        out = [(n, p) for n, p in out if any(w in n for w in wanted)]
    return out


def field(mesh, name):
    a = mesh.GetFieldData().GetArray(name)
    return a.GetTuple1(0) if a is not None and a.GetNumberOfTuples() else float("nan")


def delaunay_seconds(mesh):
    """One vtkDelaunay3D of the mesh's points: the peer timing."""
    points = vtkUnstructuredGrid()
    points.SetPoints(mesh.GetPoints())
    d = vtkDelaunay3D()
    d.SetInputData(points)
    start = time.perf_counter()
    d.Update()
    return time.perf_counter() - start


def run(name, proxy, mode, seed):
    m = ODTMesher(Input=proxy)
    m.RemeshBoundary = 1 if mode == "default" else 0
    m.RandomSeed = seed
    errors = []
    algorithm = m.GetClientSideObject()

    @calldata_type(VTK_STRING)
    def on_error(obj, event, calldata):
        errors.append(" ".join(str(calldata).split()))
    algorithm.AddObserver("ErrorEvent", on_error)
    start = time.perf_counter()
    m.UpdatePipeline()
    seconds = time.perf_counter() - start
    mesh = servermanager.Fetch(m)
    row = {"surface": name, "mode": mode, "seed": seed, "seconds": seconds}
    if mesh.GetNumberOfCells() == 0:
        row["error"] = errors[0][-200:] if errors else "empty output"
        Delete(m)
        return row
    row.update({
        "vertices": mesh.GetNumberOfPoints(),
        "tets": mesh.GetNumberOfCells(),
        "min_dihedral": field(mesh, "MinDihedralAngle"),
        "max_dihedral": field(mesh, "MaxDihedralAngle"),
        "mean_radius_ratio": field(mesh, "MeanRadiusRatio"),
        "below10": int(field(mesh, "SliversBelow10")),
        "free_below15": int(field(mesh, "SliversBelowBound") - field(mesh, "LockedSlivers")),
        "locked": int(field(mesh, "LockedSlivers")),
        "peer_seconds": delaunay_seconds(mesh),
        "remeshed": int(field(mesh, "BoundaryRemeshed")),
    })
    Delete(m)
    return row


def print_table(rows, seeds):
    # The seed column only when several seeds ran.
    seed = (lambda r: " %d |" % r["seed"]) if seeds > 1 else (lambda r: "")
    print("| surface |%s boundary | vertices | tets | min∠ | max∠ | avg radius ratio | < 10° | free < 15° | locked "
          "< 15° | time (s) | time / one Delaunay3D | targets met |" % (" seed |" if seeds > 1 else ""))
    print("|---|%s---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|" % ("---:|" if seeds > 1 else ""))
    for r in rows:
        mode = "remeshed (default)" if r["mode"] == "default" else "kept"
        if r["mode"] == "default" and r.get("remeshed") == 0:
            mode = "default: remeshing failed, input kept"
        if "error" in r:
            print("| %s |%s %s | – | – | – | – | – | – | – | – | %.1f | – | failed: %s |" % (
                r["surface"], seed(r), mode, r["seconds"], r["error"].replace("|", "/")))
            continue
        met = r["free_below15"] == 0 and r["mean_radius_ratio"] >= 0.87
        print("| %s |%s %s | %d | %d | %.2f° | %.2f° | %.3f | %d | %d | %d | %.1f | %.0f | %s |" % (
            r["surface"], seed(r), mode, r["vertices"], r["tets"], r["min_dihedral"], r["max_dihedral"],
            r["mean_radius_ratio"], r["below10"], r["free_below15"], r["locked"], r["seconds"],
            r["seconds"] / max(r["peer_seconds"], 1e-9), "yes" if met else "no"))
    for mode in sorted({r["mode"] for r in rows}):
        ran = [r for r in rows if r["mode"] == mode]
        met = [r for r in ran if "error" not in r and r["free_below15"] == 0 and r["mean_radius_ratio"] >= 0.87]
        print("\n%s: targets met on %d of %d runs%s." % (
            "remeshed (default)" if mode == "default" else "kept", len(met), len(ran),
            "" if len(met) == len(ran) else " (not: %s)" % ", ".join(
                "%s seed %d" % (r["surface"], r["seed"]) for r in ran if r not in met)))
    sys.stdout.flush()


def main():
    args = parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    modes = [m.strip() for m in args.modes.split(",") if m.strip()]
    seeds = [int(s) for s in args.seeds.split(",") if s.strip()]
    rows = []
    total = time.perf_counter()
    for name, proxy in surfaces(args):
        for mode, seed in [(m, s) for m in modes for s in seeds]:
            print("meshing %s (%s, seed %d)" % (name, mode, seed), file=sys.stderr, flush=True)
            row = run(name, proxy, mode, seed)
            print("  %s" % (row.get("error") or "%.1f s, min %.2f°, radius ratio %.3f" % (
                row["seconds"], row["min_dihedral"], row["mean_radius_ratio"])), file=sys.stderr, flush=True)
            rows.append(row)
    print_table(rows, len(seeds))
    print("\nTotal %.0f s (pvbatch, one mesher at a time)." % (time.perf_counter() - total))
    if args.csv:
        keys = ["surface", "mode", "seed", "vertices", "tets", "min_dihedral", "max_dihedral", "mean_radius_ratio",
                "below10", "free_below15", "locked", "remeshed", "seconds", "peer_seconds", "error"]
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            for r in rows:
                w.writerow({k: r.get(k, "") for k in keys})
    return 0


if __name__ == "__main__":
    sys.exit(main())

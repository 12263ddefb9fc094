#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Runs odtmesh on every case of the fuzz corpus and judges the outcome.

    /usr/bin/python3 Testing/Fuzz/run_corpus.py --odtmesh PATH/odtmesh --corpus DIR
        [--timeout SECONDS] [--jobs N] [--prefix "CMD ..."]

Every case must end in one of two ways:
  - a clean error: exit status 1 or 2 and an 'odtmesh: error:' line on
    stderr (and, if the manifest says so, a given word in it);
  - exit status 0 (or 3: written below the quality floor, issue 34) with
    a mesh that passes the validity check: tetrahedra only, every volume
    positive, the boundary faces of the mesh exactly the input's triangles
    (compared by their corners' coordinates, which the mesher keeps bit for
    bit), the input point of every boundary vertex
    named by InputPointId, and the tets' total volume equal to the volume
    the input's triangles enclose (1e-9 relative).
A signal, a timeout (a hang), an unknown exit status, an invalid mesh
with status 0, or a sanitizer report on stderr (AddressSanitizer,
LeakSanitizer, UBSan's "runtime error:", whatever the exit status: a leak
found after a clean error would otherwise pass) fails the case. A surface
that odtmesh reports as repaired (its 'surface repair' line) is checked as
a remeshed one: positive volumes, a closed boundary. Cases whose manifest
entry expects "valid" or
"error" must end that way. Prints one line per case and the counts;
exit status 1 if any case failed.

--prefix runs odtmesh under another command (valgrind, time, ...).
--skip WORD (repeatable) leaves out the cases whose name contains WORD;
scripts/check-sanitizers.sh runs the reduced corpus, --skip _noise_: the
hostile named cases and the broken surfaces (corrupted ids, truncated and
bit-flipped files), without the coordinate-noise cases, which are valid
surfaces meshed again.
"""
import argparse
import json
import os
import shlex
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

# What ASan, LSan and UBSan print at the start of a report.
SANITIZER_REPORT = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:")

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from odt_bounded_run import run_bounded  # noqa: E402
from odt_test_support import check, summary  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

VTK_TETRA = 10
READERS = {".vtp": vtkXMLPolyDataReader, ".stl": vtkSTLReader, ".ply": vtkPLYReader, ".vtk": vtkPolyDataReader}


def read_text_polygons(path):
    """.off and .obj as odtmesh reads them (the core's readers, odtMeshFiles.h):
    x y z per vertex, polygons fanned into triangles (the corpus has only triangles)."""
    pts, tris = [], []
    with open(path, errors="replace") as f:
        lines = [l.split("#")[0].split() for l in f]
    lines = [l for l in lines if l]
    if path.lower().endswith(".off"):
        # "OFF" alone on its line, the counts on the next; or all on the first.
        head = 2 if len(lines[0]) == 1 else 1
        counts = lines[1] if head == 2 else lines[0][1:]
        nv, nf = int(counts[0]), int(counts[1])
        pts = [[float(v) for v in l[:3]] for l in lines[head:head + nv]]
        polys = [[int(i) for i in l[1:1 + int(l[0])]] for l in lines[head + nv:head + nv + nf]]
    else:
        polys = []
        for l in lines:
            if l[0] == "v":
                pts.append([float(v) for v in l[1:4]])
            elif l[0] == "f":
                ids = [int(c.split("/")[0]) for c in l[1:]]
                polys.append([i - 1 if i > 0 else len(pts) + i for i in ids])
    for poly in polys:
        tris.extend([poly[0], poly[k], poly[k + 1]] for k in range(1, len(poly) - 1))
    return np.array(pts, dtype=np.float64).reshape(-1, 3), np.array(tris, dtype=np.int64).reshape(-1, 3)


def read_input_triangles(path):
    """The input's points and triangles as odtmesh reads them (the same
    reader; polygons triangulated)."""
    if os.path.splitext(path)[1].lower() in (".off", ".obj"):
        return read_text_polygons(path)
    reader = READERS[os.path.splitext(path)[1].lower()]()
    reader.SetFileName(path)
    t = vtkTriangleFilter()
    t.SetInputConnection(reader.GetOutputPort())
    t.PassVertsOff()
    t.PassLinesOff()
    t.Update()
    poly = t.GetOutput()
    pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    tris = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return pts, tris


def corner_key(pts, tri):
    return tuple(sorted(tuple(pts[i]) for i in tri))


def check_mesh(mesh_path, input_path, kept=True):
    """Empty list when the mesh is valid, else what is wrong. `kept`: the
    input triangles were kept (else remeshed: the boundary must be closed)."""
    problems = []
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(mesh_path)
    r.Update()
    mesh = r.GetOutput()
    if mesh.GetNumberOfCells() == 0 or mesh.GetPoints() is None:
        return ["the .vtu has no cells"]
    pts = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    types = vtk_to_numpy(mesh.GetCellTypesArray())
    if not np.all(types == VTK_TETRA):
        return ["cells other than tetrahedra"]
    tets = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4).astype(np.int64)
    p0, p1, p2, p3 = (pts[tets[:, k]] for k in range(4))
    volumes = np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), p3 - p0) / 6.0
    if not np.all(volumes > 0):
        problems.append("%d tetrahedra with a non-positive volume" % int((volumes <= 0).sum()))
    # Boundary faces: used by one tet.
    faces = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 3, 2]], tets[:, [0, 1, 3]], tets[:, [0, 2, 1]]])
    keys = np.sort(faces, axis=1)
    unique, counts = np.unique(keys, axis=0, return_counts=True)
    if np.any(counts > 2):
        problems.append("faces shared by more than two tetrahedra")
    boundary = unique[counts == 1]
    if not kept:
        # A remeshed boundary: closed (every edge of the boundary faces in two of them).
        edges = np.sort(np.concatenate([boundary[:, [0, 1]], boundary[:, [1, 2]], boundary[:, [0, 2]]]), axis=1)
        _, edge_counts = np.unique(edges, axis=0, return_counts=True)
        if np.any(edge_counts != 2):
            problems.append("the remeshed boundary is not closed")
        return problems
    in_pts, in_tris = read_input_triangles(input_path)
    expected = set()
    for t in in_tris:
        key = corner_key(in_pts, t)
        if len(set(key)) == 3:  # triangles that merging coincident points makes degenerate are dropped
            expected.add(key)
    got = set(corner_key(pts, t) for t in boundary)
    if got != expected:
        problems.append("boundary faces differ from the input triangles (%d vs %d, %d in common)" %
                        (len(got), len(expected), len(got & expected)))
    ids = mesh.GetPointData().GetArray("InputPointId")
    if ids is None:
        problems.append("no InputPointId array")
    else:
        ids = vtk_to_numpy(ids).astype(np.int64)
        mapped = ids >= 0
        if np.any(ids[mapped] >= len(in_pts)) or not np.array_equal(pts[mapped], in_pts[ids[mapped]]):
            problems.append("InputPointId does not map boundary vertices to their input points")
    # Relative to the box's centre: far from the origin the products cancel.
    centre = 0.5 * (in_pts.min(axis=0) + in_pts.max(axis=0))
    a, b, c = (in_pts[in_tris[:, k]] - centre for k in range(3))
    enclosed = abs(float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0))
    total = float(volumes.sum())
    if abs(total - enclosed) > 1e-9 * max(abs(enclosed), 1e-300):
        problems.append("volume %.17g, the input encloses %.17g" % (total, enclosed))
    return problems



def run_case(case, args):
    corpus = args.corpus
    surface = os.path.join(corpus, case["file"])
    out = os.path.join(args.work, case["name"] + ".vtu")
    # odtmesh takes the last of a repeated option: the case's own args win.
    extra = shlex.split(args.default_args) + [os.path.join(corpus, a) if a.endswith(".vti") else a
                                              for a in case["args"]]
    # The input triangles kept unless the case asks for the default mode:
    # what a given boundary survives is the question, and its faces can be
    # checked exactly.
    kept = "--remesh-boundary" not in extra
    if kept:
        extra.append("--keep-boundary")
    cmd = shlex.split(args.prefix) + [args.odtmesh, surface] + extra + ["-o", out]
    start = time.monotonic()
    p = run_bounded(cmd, args.timeout, args.wall_factor * args.timeout, poll=0.1)
    if p.timed_out:
        return case, "hang", p.timed_out, time.monotonic() - start
    seconds = time.monotonic() - start
    reports = [l for l in p.stderr.splitlines() if any(r in l for r in SANITIZER_REPORT)]
    if reports:
        return case, "sanitizer", "exit %d; %s; stderr: %s" % (p.returncode, reports[0], p.stderr[-2000:]), seconds
    errors = [l for l in p.stderr.splitlines() if l.startswith("odtmesh: error:")]
    # Exit 3 (issue 34): the mesh is written but below the quality floor; it
    # must be as valid as any other.
    if p.returncode in (0, 3):
        # A surface the default SurfaceRepair (Auto) repaired is not the
        # input's triangles any more: its mesh is checked as a remeshed one
        # (positive tets, closed boundary).
        repaired = any(l.startswith("surface repair") and "not repaired" not in l for l in p.stdout.splitlines())
        problems = check_mesh(out, surface, kept and not repaired)
        if problems:
            return case, "invalid", "; ".join(problems), seconds
        # The volume check assumes a consistently oriented input: a repaired
        # one is checked by its faces and volumes only (done above).
        return case, "valid", "", seconds
    if p.returncode in (1, 2) and errors:
        if case.get("message") and case["message"].lower() not in errors[0].lower():
            return case, "wrong message", errors[0], seconds
        return case, "error", errors[0], seconds
    if p.returncode < 0:
        return case, "crash", "killed by signal %d; stderr: %s" % (-p.returncode, p.stderr[-300:]), seconds
    return case, "crash", "exit %d without an error line; stderr: %s" % (p.returncode, p.stderr[-300:]), seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--odtmesh", required=True)
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--timeout", type=float, default=240.0,
                    help="CPU seconds (all threads) per case before it counts as a hang")
    ap.add_argument("--wall-factor", type=float, default=4.0,
                    help="a case is also a hang past this many times --timeout seconds by the clock")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--prefix", default="")
    ap.add_argument("--only", default="", help="run the cases whose name contains this")
    ap.add_argument("--skip", action="append", default=[], help="leave out the cases whose name contains this")
    ap.add_argument("--default-args", default="",
                    help="odtmesh options put before every case's own (which win where both set one): the "
                         "sanitizer tier's smaller runs, e.g. '--points 60 --optimizer lbfgs --max-iterations 10'")
    args = ap.parse_args()
    cases = json.load(open(os.path.join(args.corpus, "manifest.json")))
    cases = [c for c in cases if args.only in c["name"] and not any(w in c["name"] for w in args.skip)]
    counts = {}
    with tempfile.TemporaryDirectory(prefix="odt-fuzz-") as work:
        args.work = work
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for case, outcome, detail, seconds in pool.map(lambda c: run_case(c, args), cases):
                counts[outcome] = counts.get(outcome, 0) + 1
                expected = case["expect"]
                ok = outcome in ("valid", "error") and expected in ("any", outcome)
                check(ok, "%s: %s (expected %s) in %.2f s" % (case["name"], outcome, expected, seconds), detail)
    print("%d cases: %s" % (len(cases), ", ".join("%d %s" % (n, k) for k, n in sorted(counts.items()))))
    return summary()


if __name__ == "__main__":
    sys.exit(main())

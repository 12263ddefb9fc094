#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The filters under MPI give the serial result.

    /usr/bin/python3 Testing/Python/test_mpi.py --mpiexec mpiexec --pvbatch pvbatch --plugin ODTMesh.so
        --data DATA_DIR --tmp DIR [--ranks 2]

Runs Testing/Python/mpi_pipelines.py with pvbatch alone, then under
`mpiexec -n 2 pvbatch --mpi` (as root with --allow-run-as-root; always with
--oversubscribe), and checks:
- the MPI run ends, within a time limit, with status 0 and no error or
  warning from any rank (rank 1 used to report "Empty input", rank 0 a
  density grid covering 52.5% of the domain);
- ODTMesher (the reader's surface with a density grid the reader splits
  over the ranks) and its Boundary output, ODTSurfaceRemesher,
  ODTSizingField and ODTSizingField -> ODTMesher give the serial result:
  the same points (bit for bit), cells and arrays;
- ODTMesher on a surface spread over the ranks (RedistributeDataSet ->
  ExtractSurface) gives a valid mesh of the whole cube: positive tets,
  volume 8, the 432 input triangles as its boundary (the gathered pieces'
  numbering differs from the serial run's, so the mesh may too).
Prints one line per check; exits with status 1 if any fails.
"""
import argparse
import os
import re
import shutil
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, run, summary  # noqa: E402

IDENTICAL = ["mesher.vtu", "mesher_boundary.vtp", "remesher.vtp", "sizing.vti", "sized_mesher.vtu"]


def read(path):
    reader = vtkXMLImageDataReader() if path.endswith(".vti") else (
        vtkXMLPolyDataReader() if path.endswith(".vtp") else vtkXMLUnstructuredGridReader())
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def arrays(data):
    """Points, cells and every numeric point/cell array of `data`, as numpy arrays."""
    out = {}
    if not data.IsA("vtkImageData") and data.GetPoints() is not None:
        out["points"] = vtk_to_numpy(data.GetPoints().GetData())
    if data.IsA("vtkUnstructuredGrid"):
        out["cells"] = vtk_to_numpy(data.GetCells().GetConnectivityArray())
    elif data.IsA("vtkPolyData"):
        out["cells"] = vtk_to_numpy(data.GetPolys().GetConnectivityArray())
    else:
        out["extent"] = np.array(data.GetExtent())
        out["origin"] = np.array(data.GetOrigin())
        out["spacing"] = np.array(data.GetSpacing())
    for kind, attributes in (("point", data.GetPointData()), ("cell", data.GetCellData())):
        for i in range(attributes.GetNumberOfArrays()):
            a = attributes.GetArray(i)
            if a is not None:
                out["%s %s" % (kind, a.GetName())] = vtk_to_numpy(a)
    return out


def check_valid_cube(path):
    g = read(path)
    pts = vtk_to_numpy(g.GetPoints().GetData())
    tets = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 4)
    a, b, c, d = (pts[tets[:, k]] for k in range(4))
    vol = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0
    faces = {}
    for t in tets:
        for f in ((0, 1, 3), (1, 2, 3), (2, 0, 3), (0, 2, 1)):
            key = tuple(sorted(int(t[k]) for k in f))
            faces[key] = faces.get(key, 0) + 1
    boundary = [k for k, n in faces.items() if n == 1]
    cube = read(os.path.join(args.data, "cube_coarse.vtp"))
    cube_pts = vtk_to_numpy(cube.GetPoints().GetData())
    cube_tris = vtk_to_numpy(cube.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    as_coords = lambda p, tris: {tuple(sorted(tuple(p[v]) for v in tri)) for tri in tris}  # noqa: E731
    name = os.path.basename(path)
    check(bool(np.all(vol > 0)), "%s (MPI): every tet positive" % name, "min volume %g" % vol.min())
    check(abs(vol.sum() - 8.0) < 1e-9, "%s (MPI): volume 8 within 1e-9" % name, "%.12g" % vol.sum())
    check(as_coords(pts, boundary) == as_coords(cube_pts, cube_tris),
          "%s (MPI): the boundary faces are the 432 input triangles" % name, "%d faces" % len(boundary))


parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--mpiexec", required=True)
parser.add_argument("--pvbatch", required=True)
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--tmp", required=True)
parser.add_argument("--ranks", type=int, default=2)
args = parser.parse_args()
tmp = os.path.abspath(args.tmp)
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mpi_pipelines.py")
common = [script, "--plugin", args.plugin, "--data", args.data]

serial = os.path.join(tmp, "serial")
p = run([args.pvbatch] + common + ["--out", serial], timeout=300)
check(p.returncode == 0, "serial pvbatch run: exit 0", p.stderr.strip()[-300:])

parallel = os.path.join(tmp, "mpi")
mpi = [args.mpiexec, "--oversubscribe", "-n", str(args.ranks)]
if os.geteuid() == 0:
    mpi.insert(1, "--allow-run-as-root")
try:
    p = run(mpi + [args.pvbatch, "--mpi"] + common + ["--out", parallel], timeout=300)
except Exception as e:  # noqa: BLE001 - a hang is a failure, not a crash of the test
    check(False, "the MPI run ends within 300 s", str(e))
    sys.exit(summary())
log = p.stdout + p.stderr
check(p.returncode == 0, "mpiexec -n %d pvbatch --mpi: exit 0" % args.ranks, log.strip()[-300:])
# The quality floor's warning (issue 34) is the verdict on the deliberately quick
# pipelines (few iterations, no sliver perturbation): expected, and the same on
# every rank count, so it is not a problem of the MPI run.
problems = [l for l in log.splitlines()
            if (re.search(r"\b(ERR|WARN)\|", l) and "Quality floor not met" not in l)
            or "Empty input" in l]
check(not problems, "no error or warning from any rank", "; ".join(problems)[:400])
ranks = open(os.path.join(parallel, "ranks.txt")).read().strip() if os.path.exists(
    os.path.join(parallel, "ranks.txt")) else "?"
check(ranks == str(args.ranks), "the run had %d ranks" % args.ranks, ranks)

for name in IDENTICAL:
    a, b = os.path.join(serial, name), os.path.join(parallel, name)
    if not check(os.path.isfile(a) and os.path.isfile(b), "%s written by both runs" % name):
        continue
    sa, sb = arrays(read(a)), arrays(read(b))
    # Fetch sends an image's origin and spacing from the server ranks with 6
    # significant digits (its arrays exactly): those two within 1e-5.
    inexact = {"origin", "spacing"} if parallel else set()

    def same(k):
        if k not in sa or k not in sb or sa[k].shape != sb[k].shape:
            return False
        if k in inexact:
            return bool(np.allclose(sa[k], sb[k], rtol=1e-5, atol=0))
        return bool(np.array_equal(sa[k], sb[k]))
    differing = sorted(k for k in set(sa) | set(sb) if not same(k))
    # Seconds (history) and timings are not in these outputs; everything else must match.
    check(not differing and len(sa) > 2, "%s: MPI = serial (%d arrays compared, bit for bit; an image's origin "
          "and spacing within 1e-5)" % (name, len(sa)),
          "differing: %s" % differing)
if os.path.isfile(os.path.join(parallel, "redistributed_mesher.vtu")):
    check_valid_cube(os.path.join(parallel, "redistributed_mesher.vtu"))
else:
    check(False, "redistributed_mesher.vtu written by the MPI run")
sys.exit(summary())

#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Tests of the odtmesh command-line program.

    /usr/bin/python3 Testing/Python/test_odtmesh.py --odtmesh PATH/odtmesh --data DATA_DIR
        [--pvpython pvpython] [--tmp DIR]

Use Debian's /usr/bin/python3: it has vtkmodules (python3-paraview) and numpy.

Runs odtmesh on Data/cube_coarse.vtp and on Data/sphere.vtp with
Data/sphere_r2_density.vti and on Data/thin_thick.vtp with --auto-density
(the sizing field: the fin's tets must be smaller), checks the exit status, the printed summary (and
that its numbers agree with the written file), the .vtu (inline binary, not
appended; tetrahedra only; positive volumes computed with numpy; total
volume), reads it back with pvpython, and checks that bad command lines and a
bad (open) surface fail with a non-zero status and one 'odtmesh: error:' line
on stderr. Prints one line per check; exits with status 1 if any fails.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import traceback

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import (vtkXMLPolyDataReader, vtkXMLPolyDataWriter,
                                 vtkXMLUnstructuredGridReader)
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkCellArray

VTK_TETRA = 10
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, run, summary  # noqa: E402


# ---------------------------------------------------------------- helpers
def read_surface(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def surface_volume(poly):
    """Volume enclosed by a closed, outward triangle surface (divergence theorem)."""
    pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    tri = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def read_mesh(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def mesh_arrays(mesh):
    pts = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    types = vtk_to_numpy(mesh.GetCellTypesArray())
    cells = mesh.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    conn = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    return pts, types, offsets, conn


def tet_volumes(pts, tets):
    p0, p1, p2, p3 = (pts[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), p3 - p0) / 6.0


def unique_edges(tets):
    pairs = np.concatenate([tets[:, [i, j]] for i in range(4) for j in range(i + 1, 4)])
    pairs.sort(axis=1)
    return np.unique(pairs, axis=0)


def field_value(mesh, name):
    a = mesh.GetFieldData().GetAbstractArray(name)
    if a is None or a.GetNumberOfTuples() == 0:
        return None
    if a.GetDataTypeAsString() == "unsigned char" and a.GetNumberOfTuples() > 1:
        # Text fields are written as their UTF-8 bytes (meshio cannot read text arrays).
        return bytes(int(a.GetTuple1(i)) for i in range(a.GetNumberOfTuples())).decode()
    return a.GetTuple1(0) if hasattr(a, "GetTuple1") else a.GetValue(0)


def cell_array(mesh, name):
    a = mesh.GetCellData().GetArray(name)
    return None if a is None else vtk_to_numpy(a).astype(np.float64)


SUMMARY = {
    # key: (regex on stdout, what it is)
    "vertices/tets": r"^output\s+(\d+) vertices, (\d+) tetrahedra(?: \((\d+) Steiner points\))?\s*$",
    "boundary": r"^boundary\s+(\d+) vertices, (\d+) triangles( \(remeshed\))?\s*$",
    "iterations": r"^iterations\s+(\d+), stopped: (.+)$",
    "energy": r"^ODT energy\s+(\S+)\s*$",
    "radius ratio": r"^radius ratio\s+average (\S+), minimum (\S+)\s*$",
    "dihedral": r"^dihedral angles\s+minimum (\S+)°, maximum (\S+)°\s*$",
    "slivers": r"^min dihedral\s+(\d+) tets < 10°, (\d+) tets < 20°\s*$",
    "volume": r"^total volume\s+(\S+)\s*$",
    "time": r"^meshing time\s+(\S+) s\s*$",
    "output file": r"^output file\s+(.+)$",
}


def parse_summary(stdout):
    found = {}
    for key, pattern in SUMMARY.items():
        m = re.search(pattern, stdout, re.MULTILINE)
        check(m is not None, "summary has the '%s' line" % key, m.group(0).strip() if m else "missing")
        found[key] = m
    return found


def close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


def check_summary_against_mesh(s, mesh, out_path):
    """The printed numbers are those of the file that was written."""
    nv, nt = mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()
    if s["vertices/tets"]:
        check(int(s["vertices/tets"].group(1)) == nv and int(s["vertices/tets"].group(2)) == nt,
              "summary vertex/tet counts match the .vtu", "%s vs %d vertices, %d tets" %
              (s["vertices/tets"].group(0).split(None, 1)[1], nv, nt))
    if s["iterations"]:
        it = field_value(mesh, "Iterations")
        check(it is not None and int(s["iterations"].group(1)) == int(it),
              "summary iterations match the Iterations field", "%s vs %r" % (s["iterations"].group(1), it))
        reason = field_value(mesh, "StopReason")
        check(reason is not None and s["iterations"].group(2).strip() == str(reason),
              "summary stop reason matches the StopReason field", "%r vs %r" % (s["iterations"].group(2), reason))
    if s["energy"]:
        e = field_value(mesh, "ODTEnergy")
        check(e is not None and close(float(s["energy"].group(1)), e, 1e-5),
              "summary energy matches the ODTEnergy field", "%s vs %r" % (s["energy"].group(1), e))
    rr = cell_array(mesh, "RadiusRatio")
    if s["radius ratio"] and rr is not None and rr.size:
        avg, mn = float(s["radius ratio"].group(1)), float(s["radius ratio"].group(2))
        check(abs(avg - rr.mean()) <= 6e-5 and abs(mn - rr.min()) <= 6e-5 and 0 < mn <= avg <= 1,
              "summary radius ratio matches the RadiusRatio array, 0 < min <= average <= 1",
              "printed %.4f/%.4f, file %.4f/%.4f" % (avg, mn, rr.mean(), rr.min()))
    dmin, dmax = cell_array(mesh, "MinDihedralAngle"), cell_array(mesh, "MaxDihedralAngle")
    if s["dihedral"] and dmin is not None and dmax is not None and dmin.size:
        lo, hi = float(s["dihedral"].group(1)), float(s["dihedral"].group(2))
        check(abs(lo - dmin.min()) <= 6e-3 and abs(hi - dmax.max()) <= 6e-3 and 0 < lo < 70.53 < hi < 180,
              "summary dihedral angles match the arrays, 0 < min < 70.53 < max < 180",
              "printed %.2f/%.2f, file %.2f/%.2f" % (lo, hi, dmin.min(), dmax.max()))
    if s["slivers"] and dmin is not None:
        b10, b20 = int(s["slivers"].group(1)), int(s["slivers"].group(2))
        check(b10 == int((dmin < 10).sum()) and b20 == int((dmin < 20).sum()) and b10 <= b20,
              "summary sliver counts (< 10°, < 20°) match MinDihedralAngle",
              "printed %d/%d, file %d/%d" % (b10, b20, (dmin < 10).sum(), (dmin < 20).sum()))
    if s["time"]:
        t = float(s["time"].group(1))
        check(t >= 0, "summary meshing time is a non-negative number of seconds", "%g s" % t)
    if s["output file"]:
        check(s["output file"].group(1).strip() == out_path, "summary names the output file")


def check_vtu(out_path, expected_volume, what):
    """Reads the .vtu written by odtmesh and checks it; returns the mesh."""
    check(os.path.isfile(out_path), "%s: the output file exists" % what)
    if not os.path.isfile(out_path):
        return None
    with open(out_path, "rb") as f:
        raw = f.read()
    check(b"<AppendedData" not in raw and b'format="appended"' not in raw,
          "%s: the .vtu is not in appended mode (no <AppendedData>)" % what)
    check(b'format="binary"' in raw, "%s: the .vtu arrays are inline binary" % what)
    mesh = read_mesh(out_path)
    nc = mesh.GetNumberOfCells()
    if not check(nc > 0 and mesh.GetPoints() is not None, "%s: vtkXMLUnstructuredGridReader reads cells" % what,
                 "%d cells, %d points" % (nc, mesh.GetNumberOfPoints())):
        return None
    pts, types, offsets, conn = mesh_arrays(mesh)
    check(bool(np.all(types == VTK_TETRA)), "%s: tetrahedra only" % what, "types %s" % sorted(set(types.tolist())))
    check(bool(np.all(np.diff(offsets) == 4)), "%s: every cell has 4 points" % what)
    tets = conn.reshape(-1, 4)
    check(int(tets.min()) >= 0 and int(tets.max()) < len(pts), "%s: point ids in range" % what)
    check(len(np.unique(np.sort(tets, axis=1), axis=0)) == len(tets), "%s: no duplicate tetrahedra" % what)
    vol = tet_volumes(pts, tets)
    check(bool(np.all(vol > 0)), "%s: every tetrahedron has a positive volume (numpy)" % what,
          "min %.3g, %d non-positive" % (vol.min(), (vol <= 0).sum()))
    total = float(vol.sum())
    if expected_volume is not None:  # None: a remeshed boundary, whose volume the caller checks
        check(close(total, expected_volume, 1e-9), "%s: volume sum (numpy) = %.9g within 1e-9 relative"
              % (what, expected_volume), "sum %.15g, rel. error %.2g" % (total, abs(total - expected_volume) /
                                                                           expected_volume))
    va = cell_array(mesh, "Volume")
    if check(va is not None, "%s: the .vtu has the Volume cell array" % what):
        check(bool(np.allclose(va, vol, rtol=1e-9, atol=1e-15)), "%s: Volume array = numpy volumes" % what,
              "max diff %.3g" % np.abs(va - vol).max())
    for name in ("RadiusRatio", "MinDihedralAngle", "MaxDihedralAngle"):
        check(cell_array(mesh, name) is not None, "%s: the .vtu has the %s cell array" % (what, name))
    for name in ("Density", "BoundaryPoint"):
        check(mesh.GetPointData().GetArray(name) is not None, "%s: the .vtu has the %s point array" % (what, name))
    return mesh


def pvpython_cells(pvpython, path):
    code = ("from paraview.simple import *; r = XMLUnstructuredGridReader(FileName=[%r]); r.UpdatePipeline(); "
            "print(r.GetDataInformation().GetNumberOfCells())" % path)
    p = run([pvpython, "-c", code])
    numbers = re.findall(r"^\s*(\d+)\s*$", p.stdout, re.MULTILINE)
    return p, int(numbers[-1]) if numbers else None


# ---------------------------------------------------------------- tests
def test_uniform(args, tmp):
    print("--- odtmesh --keep-boundary on cube_coarse.vtp, 300 points, seed 1")
    src = os.path.join(args.data, "cube_coarse.vtp")
    out = os.path.join(tmp, "cube_coarse.vtu")
    p = run([args.odtmesh, src, "--keep-boundary", "--points", "300", "--seed", "1", "-o", out])
    print(p.stdout, end="")
    check(p.returncode == 0, "exit status 0", "status %d, stderr %r" % (p.returncode, p.stderr.strip()[-300:]))
    check("error" not in p.stderr, "nothing about errors on stderr", repr(p.stderr.strip()[-300:]))
    s = parse_summary(p.stdout)
    if s["boundary"]:
        check(s["boundary"].group(1) == "218" and s["boundary"].group(2) == "432",
              "summary boundary: 218 vertices, 432 triangles", s["boundary"].group(0).strip())
    if s["volume"]:
        check(close(float(s["volume"].group(1)), 8.0, 1e-6), "summary total volume is 8", s["volume"].group(1))
    check(re.search(r"^interior points\s+300 requested\s*$", p.stdout, re.MULTILINE) is not None,
          "summary: 300 interior points requested")
    mesh = check_vtu(out, 8.0, "cube")
    if mesh is None:
        return None
    check(field_value(mesh, "QualityMet") == 1, "cube: field data QualityMet = 1 (above the quality floor)",
          repr(field_value(mesh, "QualityMet")))
    steiner = field_value(mesh, "SteinerPoints")
    steiner = int(steiner) if steiner is not None else 0
    inserted = int(field_value(mesh, "InsertedPoints") or 0)
    removed = int(field_value(mesh, "RemovedPoints") or 0)
    check(mesh.GetNumberOfPoints() == 218 + 300 + steiner + inserted - removed,
          "cube: 218 + 300 + SteinerPoints + InsertedPoints - RemovedPoints vertices (the improvement is on)",
          "%d vertices, %d Steiner, %d inserted, %d removed" % (mesh.GetNumberOfPoints(), steiner, inserted,
                                                                removed))
    m = re.search(r"^improvement\s+targets \[30°, 135°\]: (\d+) tets outside, (\d+) operations .*Delaunay: (yes|no)\s*$",
                  p.stdout, re.MULTILINE)
    check(m is not None, "summary: the improvement line with the default targets")
    if m:
        check(int(m.group(1)) == int(field_value(mesh, "TetsOutsideDihedralTargets")) and
              int(m.group(2)) == int(field_value(mesh, "ImprovementOperations")) and
              (m.group(3) == "yes") == (field_value(mesh, "Delaunay") == 1),
              "summary improvement line matches the field data", m.group(0))
    check_summary_against_mesh(s, mesh, out)
    return out, mesh.GetNumberOfCells()


def test_density(args, tmp):
    print("--- odtmesh --keep-boundary on sphere.vtp with --density sphere_r2_density.vti")
    src = os.path.join(args.data, "sphere.vtp")
    grid = os.path.join(args.data, "sphere_r2_density.vti")
    out = os.path.join(tmp, "sphere_graded.vtu")
    p = run([args.odtmesh, src, "--keep-boundary", "--density", grid, "--points", "300", "--seed", "1", "-o",
             out])
    print(p.stdout, end="")
    check(p.returncode == 0, "exit status 0", "status %d, stderr %r" % (p.returncode, p.stderr.strip()[-300:]))
    check("error" not in p.stderr, "nothing about errors on stderr", repr(p.stderr.strip()[-300:]))
    m = re.search(r"^density\s+(.+) \(array '(.+)'\)\s*$", p.stdout, re.MULTILINE)
    check(m is not None and m.group(1) == grid and m.group(2) == "Density",
          "summary names the density grid and its array 'Density'", m.group(0).strip() if m else "missing")
    s = parse_summary(p.stdout)
    expected = surface_volume(read_surface(src))
    print("  sphere.vtp encloses %.12g (divergence theorem)" % expected)
    mesh = check_vtu(out, expected, "graded sphere")
    if mesh is None:
        return
    check_summary_against_mesh(s, mesh, out)
    steiner = field_value(mesh, "SteinerPoints")
    steiner = int(steiner) if steiner is not None else 0
    check(mesh.GetNumberOfPoints() == 642 + 300 + steiner, "graded sphere: 642 + 300 + SteinerPoints vertices",
          "%d vertices" % mesh.GetNumberOfPoints())

    # The density |x|^2 is high near the surface and zero at the centre: the
    # free edges must be longer near the centre than near the surface.
    pts, _, _, conn = mesh_arrays(mesh)
    rho = vtk_to_numpy(mesh.GetPointData().GetArray("Density")).astype(np.float64)
    check(float(rho.max()) > 10 * float(rho.min()), "the Density point array is graded",
          "min %.3g, max %.3g" % (rho.min(), rho.max()))
    boundary = vtk_to_numpy(mesh.GetPointData().GetArray("BoundaryPoint")) != 0
    edges = unique_edges(conn.reshape(-1, 4))
    length = np.linalg.norm(pts[edges[:, 0]] - pts[edges[:, 1]], axis=1)
    radius = np.linalg.norm(0.5 * (pts[edges[:, 0]] + pts[edges[:, 1]]), axis=1)
    free = ~(boundary[edges[:, 0]] & boundary[edges[:, 1]])
    inner = free & (radius < 0.5)
    outer = free & (radius > 0.75)
    if check(inner.any() and outer.any(), "graded sphere has free edges at |x| < 0.5 and |x| > 0.75",
             "%d inner, %d outer" % (inner.sum(), outer.sum())):
        hi, ho = float(length[inner].mean()), float(length[outer].mean())
        check(ho < hi, "graded sphere: edges near the surface (high density) are shorter than near the centre",
              "mean %.4f near the surface, %.4f near the centre" % (ho, hi))


def test_auto_density(args, tmp):
    print("--- odtmesh --auto-density on thin_thick.vtp (a block with a 0.2 thick fin)")
    src = os.path.join(args.data, "thin_thick.vtp")
    out = os.path.join(tmp, "thin_thick_auto.vtu")
    p = run([args.odtmesh, src, "--auto-density", "--sizing-dimensions", "48", "--gradation", "0.4",
             "--feature-scale", "1", "--points", "800", "--seed", "1", "--optimizer", "lbfgs",
             "--max-iterations", "30", "-o", out])
    print(p.stdout, end="")
    check(p.returncode == 0, "exit status 0", "status %d, stderr %r" % (p.returncode, p.stderr.strip()[-300:]))
    check("error" not in p.stderr, "nothing about errors on stderr", repr(p.stderr.strip()[-300:]))
    m = re.search(r"^density\s+automatic \(sizing field 48x48x48, gradation 0.4, feature scale 1\)\s*$", p.stdout,
                  re.MULTILINE)
    check(m is not None, "summary: automatic density on a 48^3 sizing field")
    m = re.search(r"^sizing\s+(\S+) \.\. (\S+) \(clamps (\S+) \.\. (\S+)\)", p.stdout, re.MULTILINE)
    if check(m is not None, "summary: sizing range and clamps"):
        lo, hi, cmin, cmax = (float(g) for g in m.groups())
        check(cmin <= lo < hi <= cmax, "sizing within the clamps and graded", m.group(0))
    mesh = check_vtu(out, 8.0 + 1.6 * 1.6 * 0.2, "thin_thick auto-density")
    if mesh is None:
        return
    pts, _, _, conn = mesh_arrays(mesh)
    tets = conn.reshape(-1, 4)
    centre = pts[tets].mean(axis=1)
    edges = np.stack([np.linalg.norm(pts[tets[:, i]] - pts[tets[:, j]], axis=1)
                      for i in range(4) for j in range(i + 1, 4)], axis=1).mean(axis=1)
    fin = centre[:, 0] > 1.1
    core = np.all(np.abs(centre) < 0.7, axis=1)
    if check(fin.any() and core.any(), "tets in the fin and in the block's core",
             "%d fin, %d core" % (fin.sum(), core.sum())):
        ratio = float(edges[core].mean() / edges[fin].mean())
        check(ratio >= 1.8, "mean tet edge length in the block's core >= 1.8 x in the fin",
              "core %.4f, fin %.4f, ratio %.3f" % (edges[core].mean(), edges[fin].mean(), ratio))


def write_open_surface(data, path):
    """cube_coarse.vtp without its first triangle (3 boundary edges), inline binary."""
    cube = read_surface(os.path.join(data, "cube_coarse.vtp"))
    tri = vtk_to_numpy(cube.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    polys = vtkCellArray()
    for t in tri[1:]:
        polys.InsertNextCell(3, [int(v) for v in t])
    open_surface = vtkPolyData()
    open_surface.SetPoints(cube.GetPoints())
    open_surface.SetPolys(polys)
    w = vtkXMLPolyDataWriter()
    w.SetInputData(open_surface)
    w.SetFileName(path)
    w.SetDataModeToBinary()  # inline: appended mode breaks ParaView's readers on Debian 12
    w.SetHeaderTypeToUInt64()
    w.SetCompressorTypeToZLib()
    ok = w.Write()
    with open(path, "rb") as f:
        check(ok == 1 and b"<AppendedData" not in f.read(), "wrote an open surface (cube minus one triangle), "
              "inline binary", path)


def test_remesh_boundary(args, tmp):
    print("--- odtmesh --remesh-boundary on the CAD-style cad_cylinder.vtp")
    src = os.path.join(args.data, "cad_cylinder.vtp")
    out = os.path.join(tmp, "cad_cylinder.vtu")
    p = run([args.odtmesh, src, "--points", "600", "--optimizer", "lbfgs", "--max-iterations", "30",
             "--remesh-boundary", "--surface-points", "700", "-o", out])
    print(p.stdout, end="")
    check(p.returncode == 0, "--remesh-boundary: exit status 0", "status %d, stderr %r" % (p.returncode,
                                                                                           p.stderr.strip()[-300:]))
    s = parse_summary(p.stdout)
    if check(s["boundary"] is not None, "--remesh-boundary: the summary has a boundary line"):
        nb = int(s["boundary"].group(1))
        check(abs(nb - 700) <= 70 and "(remeshed)" in s["boundary"].group(0),
              "--remesh-boundary: about 700 boundary vertices (--surface-points), marked remeshed",
              s["boundary"].group(0).strip())
    if os.path.exists(out):
        mesh = read_mesh(out)
        vol = cell_array(mesh, "Volume")
        check(vol is not None and float(vol.min()) > 0, "--remesh-boundary: every tet has a positive volume")


def test_improve_flags(args, tmp):
    print("--- --no-improve and --dihedral-targets")
    src = os.path.join(args.data, "cube_coarse.vtp")
    results = {}
    for name, extra in (("off", ["--no-improve"]), ("targets", ["--dihedral-targets", "25", "140"])):
        out = os.path.join(tmp, "cube_improve_%s.vtu" % name)
        p = run([args.odtmesh, src, "--points", "300", "--seed", "1", "--optimizer", "lbfgs"] + extra + ["-o", out])
        check(p.returncode == 0, "%s: exit status 0" % " ".join(extra), "status %d, stderr %r" % (
            p.returncode, p.stderr.strip()[-300:]))
        mesh = check_vtu(out, 8.0, "cube %s" % " ".join(extra))
        results[name] = (p.stdout, mesh)
    stdout, mesh = results["off"]
    if mesh is not None:
        check(re.search(r"^improvement\s+off\s*$", stdout, re.MULTILINE) is not None, "--no-improve: summary says off")
        check(field_value(mesh, "Delaunay") == 1 and field_value(mesh, "ImprovementOperations") == 0,
              "--no-improve: the output is Delaunay, no improvement operation")
    stdout, mesh = results["targets"]
    if mesh is not None:
        check(re.search(r"^improvement\s+targets \[25°, 140°\]:", stdout, re.MULTILINE) is not None,
              "--dihedral-targets 25 140: the summary shows the targets")
        dmin, dmax = field_value(mesh, "MinDihedralAngle"), field_value(mesh, "MaxDihedralAngle")
        check(dmin is not None and dmax is not None and dmin >= 20.0 and dmax <= 150.0,
              "--dihedral-targets 25 140: the dihedral range is close to the targets", "%r-%r" % (dmin, dmax))


def write_thin_plate(path, thickness=0.05):
    """A 2 x 2 x `thickness` box of 12 triangles, inline binary."""
    from vtkmodules.vtkFiltersSources import vtkCubeSource
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    box = vtkCubeSource()
    box.SetXLength(2.0)
    box.SetYLength(2.0)
    box.SetZLength(thickness)
    tri = vtkTriangleFilter()
    tri.SetInputConnection(box.GetOutputPort())
    tri.Update()
    plate = vtkPolyData()
    plate.SetPoints(tri.GetOutput().GetPoints())
    plate.SetPolys(tri.GetOutput().GetPolys())
    w = vtkXMLPolyDataWriter()
    w.SetInputData(plate)
    w.SetFileName(path)
    w.SetDataModeToBinary()
    w.Write()


def test_quality_floor(args, tmp):
    """A mesh below the quality floor (odtQualityFloor.h) is written, with QualityMet 0; when the mesher had the
    means to reach the floor (default stages, its own boundary, interior points: a default run of the 2 x 2 x 0.05
    plate with 20 interior points) one error line on stderr and the documented exit status 3; when the user's
    choice bounds the quality (the kept 12-triangle plate without interior points) a warning and exit 0. A mesh above
    the floor has QualityMet 1 (test_uniform's run)."""
    src = os.path.join(tmp, "plate.vtp")
    write_thin_plate(src)
    print("--- the quality floor: a default run of a 2 x 2 x 0.05 plate with 20 interior points")
    out = os.path.join(tmp, "plate.vtu")
    p = run([args.odtmesh, src, "--points", "20", "-o", out])
    print(p.stdout, end="")
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    check(p.returncode == 3, "below the floor: the documented exit status 3", "status %d, stderr %r" % (
        p.returncode, p.stderr.strip()[-300:]))
    check(any(l.startswith("odtmesh: error: Quality floor not met") for l in lines),
          "below the floor: an 'odtmesh: error: Quality floor not met' line", repr(p.stderr.strip()[-300:]))
    check(re.search(r"^quality floor\s+NOT met", p.stdout, re.MULTILINE) is not None,
          "below the floor: the summary says 'quality floor NOT met'")
    if check(os.path.exists(out), "below the floor: the mesh is written all the same"):
        mesh = read_mesh(out)
        check(field_value(mesh, "QualityMet") == 0, "below the floor: field data QualityMet = 0",
              repr(field_value(mesh, "QualityMet")))
        check(field_value(mesh, "MeanRadiusRatio") < 0.8, "below the floor: its mean radius ratio is below 0.8",
              repr(field_value(mesh, "MeanRadiusRatio")))
    print("--- the quality floor: the kept 12-triangle boundary of the plate, no interior point (the user's choice)")
    out = os.path.join(tmp, "plate_kept.vtu")
    p = run([args.odtmesh, src, "--keep-boundary", "--points", "0", "-o", out])
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    check(p.returncode == 0, "kept boundary, no interior point: exit 0", "status %d, stderr %r" % (
        p.returncode, p.stderr.strip()[-300:]))
    check(any(l.startswith("odtmesh: warning: Quality floor not met") for l in lines) and
          not any(l.startswith("odtmesh: error:") for l in lines),
          "kept boundary, no interior point: a warning 'Quality floor not met', no error", repr(p.stderr.strip()[-300:]))
    if check(os.path.exists(out), "kept boundary, no interior point: the mesh is written"):
        mesh = read_mesh(out)
        check(field_value(mesh, "QualityMet") == 0, "kept boundary, no interior point: QualityMet = 0",
              repr(field_value(mesh, "QualityMet")))


def test_errors(args, tmp):
    print("--- errors: each must exit non-zero with one 'odtmesh: error:' line on stderr")
    cube = os.path.join(args.data, "cube_coarse.vtp")
    open_vtp = os.path.join(tmp, "open_cube.vtp")
    write_open_surface(args.data, open_vtp)
    out = os.path.join(tmp, "error.vtu")
    cases = [
        # (what, arguments, documented exit status: 1 meshing/I/O, 2 usage)
        ("missing input file", [os.path.join(tmp, "no_such_surface.vtp"), "-o", out], 1, "no_such_surface.vtp"),
        ("--points -3", [cube, "--points", "-3", "-o", out], 2, "--points"),
        ("--points abc", [cube, "--points", "abc", "-o", out], 2, "--points"),
        ("unknown option", [cube, "--no-such-option", "-o", out], 2, "--no-such-option"),
        ("no output file", [cube, "--points", "10"], 2, "-o"),
        ("missing density grid", [cube, "--density", os.path.join(tmp, "no_such_grid.vti"), "-o", out], 1,
         "no_such_grid.vti"),
        # SurfaceRepair off: refused as before (the default repairs it: test_repair.py).
        ("open surface", [open_vtp, "--surface-repair", "off", "--points", "50", "-o", out], 1, "open surface"),
        ("--surface-points with --keep-boundary", [cube, "--keep-boundary", "--surface-points", "500", "-o",
                                                   out], 2, "--keep-boundary"),
        ("--keep-boundary with --remesh-boundary", [cube, "--keep-boundary", "--remesh-boundary", "-o", out], 2,
         "exclude each other"),
        ("--points with --edge-length", [cube, "--points", "100", "--edge-length", "0.3", "-o", out], 2,
         "--edge-length"),
        ("--edge-length -0.5", [cube, "--edge-length", "-0.5", "-o", out], 2, "--edge-length"),
        ("--max-edge-length -1", [cube, "--max-edge-length", "-1", "-o", out], 2, "--max-edge-length"),
        ("open surface, remeshed", [open_vtp, "--surface-repair", "off", "--remesh-boundary", "-o", out], 1,
         "open surface"),
        ("--auto-density with --density", [cube, "--auto-density", "--density",
                                           os.path.join(args.data, "cube_fig8_density.vti"), "-o", out], 2,
         "--auto-density"),
        ("--gradation without --auto-density", [cube, "--gradation", "0.3", "-o", out], 2, "--gradation"),
        ("--gradation 0", [cube, "--auto-density", "--gradation", "0", "-o", out], 2, "--gradation"),
        ("--feature-scale -1", [cube, "--auto-density", "--feature-scale", "-1", "-o", out], 2, "--feature-scale"),
        ("--sizing-dimensions 1", [cube, "--auto-density", "--sizing-dimensions", "1", "-o", out], 2,
         "--sizing-dimensions"),
        ("--min-size > --max-size", [cube, "--auto-density", "--min-size", "0.5", "--max-size", "0.1", "-o", out],
         1, "larger than MaximumSize"),
        ("--min-pole-angle 190", [cube, "--auto-density", "--min-pole-angle", "190", "-o", out], 2,
         "--min-pole-angle"),
        ("--auto-density on an open surface", [open_vtp, "--auto-density", "--points", "50", "-o", out], 1,
         "open surface"),
        ("--dihedral-targets 80 135", [cube, "--dihedral-targets", "80", "135", "-o", out], 2, "--dihedral-targets"),
        ("--dihedral-targets 30 (one value)", [cube, "--dihedral-targets", "30"], 2, "--dihedral-targets"),
    ]
    for what, argv, code, mention in cases:
        if os.path.exists(out):
            os.remove(out)
        p = run([args.odtmesh] + argv)
        lines = [l for l in p.stderr.splitlines() if l.strip() and not l.startswith("odtmesh: progress:")]
        check(p.returncode != 0, "%s: non-zero exit status" % what, "status %d" % p.returncode)
        check(p.returncode == code, "%s: the documented exit status %d" % (what, code), "status %d" % p.returncode)
        check(len(lines) == 1 and lines[0].startswith("odtmesh: error:"),
              "%s: exactly one stderr line, starting 'odtmesh: error:'" % what, repr(p.stderr.strip()[:300]))
        check(any(mention in l for l in lines), "%s: the message mentions %r" % (what, mention))
        check(not os.path.exists(out), "%s: no output file written" % what)
        check(p.stdout.strip() == "", "%s: nothing on stdout" % what, repr(p.stdout[:200]))

    p = run([args.odtmesh, "--help"])
    check(p.returncode == 0 and p.stdout.startswith("usage: odtmesh") and p.stderr == "",
          "--help: usage on stdout, status 0")


def project_version():
    """The VERSION of project() in the top CMakeLists.txt."""
    top = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "CMakeLists.txt")
    m = re.search(r"project\(ODTMesh VERSION (\S+)", open(top).read())
    return m.group(1) if m else None


def help_entries(usage):
    """{spelling: description} of the option lines of --help (an entry starts with two spaces and a dash; its
    description continues on the lines indented by 26 columns)."""
    entries, current = {}, None
    for line in usage.splitlines():
        if line.startswith("  -"):
            spelling, _, text = line.strip().partition("  ")
            current = spelling.strip()
            entries[current] = text.strip()
        elif current and line.startswith(" " * 26) and line.strip():
            entries[current] = (entries[current] + " " + line.strip()).strip()
        else:
            current = None
    return entries


def test_cli_talks(args, tmp):
    print("--- --version, --list-parameters, --help, --density-array, progress on stderr, --quiet")
    p = run([args.odtmesh, "--version"])
    version = project_version()
    check(p.returncode == 0 and p.stdout.strip() == "odtmesh %s" % version and p.stderr == "",
          "--version prints 'odtmesh %s' (project() in CMakeLists.txt), status 0" % version, repr(p.stdout))

    p = run([args.odtmesh, "--list-parameters"])
    rows = [l.split("\t") for l in p.stdout.strip().splitlines()]
    header = rows[0]
    rows = [dict(zip(header, r)) for r in rows[1:]]
    optimizer = [r for r in rows if r["proxy"] == "ODTMesher" and r["property"] == "Optimizer"]
    check(len(optimizer) == 1 and optimizer[0]["default"] == "GlobalODT",
          "--list-parameters: the Optimizer default by name, GlobalODT", repr(optimizer))
    for r in rows:
        if r["kind"] == "Choice":
            check(r["default"] in r["choices"].split(","),
                  "--list-parameters: %s.%s default %r is one of its choices" % (r["proxy"], r["property"],
                                                                                   r["default"]), r["choices"])

    p = run([args.odtmesh, "--help"])
    entries = help_entries(p.stdout)
    check(len(entries) > 30, "--help: the option entries parsed", "%d entries" % len(entries))
    texts = list(entries.values())
    duplicated = sorted(set(t for t in texts if texts.count(t) > 1))
    check(not duplicated, "--help: no description printed twice", repr(duplicated[:3]))
    for on, off in (("--improve", "--no-improve"), ("--remesh-boundary", "--keep-boundary")):
        named = [k for k in entries if on in k.split(", ") or off in k.split(", ")]
        check(len(named) == 1 and named[0] == on + ", " + off,
              "--help: %s and %s share one entry" % (on, off), repr(named))
    for flag in ("--version", "--quiet"):
        check(any(flag in k for k in entries), "--help documents %s" % flag)

    cube = os.path.join(args.data, "cube_coarse.vtp")
    grid = os.path.join(args.data, "cube_fig8_density.vti")
    out = os.path.join(tmp, "talks.vtu")
    p = run([args.odtmesh, cube, "--density", grid, "--density-array", "NoSuchArray", "-o", out])
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    check(p.returncode == 1 and len(lines) == 1 and "'NoSuchArray'" in lines[0] and
          "its point arrays: Density" in lines[0],
          "a wrong --density-array: one error line listing the grid's arrays (Density)", repr(p.stderr.strip()))

    # A run of several seconds (the 9009-vertex cube: about 4 s on an idle machine, the first line comes after
    # 2 s): plain progress lines on stderr when it is not a terminal, none with --quiet.
    big = os.path.join(args.data, "cube.vtp")
    start = time.monotonic()
    p = run([args.odtmesh, big, "--seed", "1", "-o", out])
    seconds = time.monotonic() - start
    progress = [l for l in p.stderr.splitlines() if l.startswith("odtmesh: progress:")]
    check(p.returncode == 0, "cube.vtp: exit status 0", p.stderr[-300:])
    check("\r" not in p.stderr, "not a terminal: no carriage return on stderr")
    if seconds > 3.0:
        check(len(progress) >= 1, "a %.1f s run: progress lines on stderr" % seconds, repr(p.stderr[-300:]))
    check(all(re.match(r"^odtmesh: progress: \S.* \d{1,3}%$", l) for l in progress),
          "each progress line names a stage and a percent", repr(progress[:3]))
    # Rate limit: a line every 5 s at most, and one per stage change or 10 %.
    check(len(progress) <= 2 + seconds / 5.0, "progress lines rate-limited (at most one per 5 s)",
          "%d lines in %.1f s" % (len(progress), seconds))
    p = run([args.odtmesh, big, "--seed", "1", "--quiet", "-o", out])
    check(p.returncode == 0 and "progress" not in p.stderr and "\r" not in p.stderr,
          "--quiet: no progress on stderr", repr(p.stderr[-300:]))

    # On a terminal: one line updated in place.
    import pty
    master, slave = pty.openpty()
    start = time.monotonic()
    proc = subprocess.Popen([args.odtmesh, big, "--seed", "1", "-o", out], stdout=subprocess.DEVNULL,
                            stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 4096)
        except OSError:
            break
        if not data:
            break
        chunks.append(data)
    proc.wait()
    os.close(master)
    seconds = time.monotonic() - start
    text = b"".join(chunks).decode("utf-8", "replace")
    check(proc.returncode == 0, "on a terminal: exit status 0", "status %d" % proc.returncode)
    if seconds > 3.0:
        updates = re.findall(r"\r\033\[Kodtmesh: (\S[^\r\n]*?) +(\d{1,3})%", text)
        check(len(updates) >= 1 and "odtmesh: progress:" not in text,
              "on a terminal: the progress line updated in place (\\r, stage, percent), no plain lines",
              "%d updates, %r" % (len(updates), text[-200:]))
        check(len(updates) <= 10 * seconds + 5, "on a terminal: at most 10 updates a second",
              "%d updates in %.1f s" % (len(updates), seconds))
        check(text.endswith("\r\033[K"), "on a terminal: the line is cleared at the end", repr(text[-80:]))


def test_too_coarse(args, tmp):
    print("--- a size larger than the part: a warning and a mesh that still represents it")
    src = os.path.join(args.data, "sphere.vtp")
    out = os.path.join(tmp, "tiny.vtu")
    p = run([args.odtmesh, src, "--edge-length", "2.5", "--max-edge-length", "8", "-o", out])
    print(p.stdout, end="")
    check(p.returncode == 0, "sphere at edge length 2.5: exit status 0", p.stderr[-300:])
    warnings = [l for l in p.stderr.splitlines() if l.startswith("odtmesh: warning:")]
    check(any("too coarse for the part" in l for l in warnings), "sphere at edge length 2.5: a warning says the "
          "size is too coarse for the part", repr(p.stderr[-400:]))
    expected = surface_volume(read_surface(src))
    mesh = check_vtu(out, None, "sphere at edge length 2.5")
    if mesh is None:
        return
    total = float(field_value(mesh, "TotalVolume"))
    # MaximumRemeshVolumeError (odtPipeline.cxx): the remeshed boundary encloses the input's volume within 10%.
    check(abs(total - expected) <= 0.1 * expected, "sphere at edge length 2.5: the mesh fills the sphere "
          "(volume %.4f within 10%%)" % expected, "%.4f" % total)
    check(mesh.GetNumberOfCells() > 1, "sphere at edge length 2.5: more than one tetrahedron",
          "%d" % mesh.GetNumberOfCells())
    # A cube loses nothing at any size: no warning, its volume exact.
    cube = os.path.join(args.data, "cube_coarse.vtp")
    p = run([args.odtmesh, cube, "--edge-length", "5", "-o", out])
    check(p.returncode == 0 and "too coarse" not in p.stderr, "cube at edge length 5: no such warning (flat faces "
          "are represented at any size)", repr(p.stderr[-300:]))


def test_pvpython(args, vtu, cells):
    print("--- the .vtu read back through paraview.simple in pvpython")
    p, n = pvpython_cells(args.pvpython, vtu)
    check(p.returncode == 0, "pvpython exit status 0", "status %d" % p.returncode)
    check("junk after document element" not in p.stderr, "pvpython: no XML parser error",
          p.stderr.strip()[-200:])
    check(n == cells, "pvpython reads the same number of cells", "pvpython %r, vtkmodules %d" % (n, cells))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--odtmesh", required=True, help="path of the odtmesh program")
    parser.add_argument("--data", required=True, help="the project's Data directory")
    parser.add_argument("--pvpython", default=shutil.which("pvpython") or "pvpython", help="pvpython program")
    parser.add_argument("--tmp", help="directory for temporary files (emptied first; default: a new temp dir)")
    args = parser.parse_args()
    args.odtmesh = os.path.abspath(args.odtmesh)
    args.data = os.path.abspath(args.data)
    if args.tmp:
        shutil.rmtree(args.tmp, ignore_errors=True)
        os.makedirs(args.tmp)
        tmp = os.path.abspath(args.tmp)
    else:
        tmp = tempfile.mkdtemp(prefix="odtmesh-test-")
    print("temporary files in %s" % tmp)

    uniform = None
    for name, fn in (("uniform", lambda: test_uniform(args, tmp)),
                     ("density", lambda: test_density(args, tmp)),
                     ("remesh boundary", lambda: test_remesh_boundary(args, tmp)),
                     ("auto density", lambda: test_auto_density(args, tmp)),
                     ("improvement flags", lambda: test_improve_flags(args, tmp)),
                     ("quality floor", lambda: test_quality_floor(args, tmp)),
                     ("errors", lambda: test_errors(args, tmp)),
                     ("the command line", lambda: test_cli_talks(args, tmp)),
                     ("too coarse", lambda: test_too_coarse(args, tmp))):
        try:
            result = fn()
            if name == "uniform":
                uniform = result
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "%s checks ran without a Python exception" % name)
    if uniform is not None:
        try:
            test_pvpython(args, *uniform)
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "pvpython checks ran without a Python exception")
    else:
        check(False, "pvpython read-back (skipped: no .vtu from the uniform run)")

    return summary()


if __name__ == "__main__":
    sys.exit(main())

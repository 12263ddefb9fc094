#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Tests of `odtmesh --optimize` (the ODT Mesh Optimizer from the command line).

    /usr/bin/python3 Testing/Python/test_optimize.py --odtmesh PATH/odtmesh --tetgen PATH/tetgen
        --data DATA_DIR [--tmp DIR]

Use Debian's /usr/bin/python3: it has vtkmodules (python3-paraview) and numpy.

TetGen's own program meshes Data/cube_coarse.vtp with -pq1.414 (the quality
mesh users bring) and writes it as Medit .mesh; this test writes the same
mesh with two regions (by the side of x = 0 the centroid is on) as Gmsh 2.2
and 4.1 .msh and as .vtu. Then:
  - odtmesh --optimize on the .mesh: exit 0, the summary's quality improves,
    the output's boundary faces are the input's bit for bit, positive
    volumes, the volume kept;
  - on the three two-region files: the interface faces are kept bit for bit
    (RegionId carried to the output), and the three readers give the same
    output mesh;
  - bad command lines and files fail with one 'odtmesh: error:' line.
"""
import argparse
import os
import re
import shutil
import sys
import tempfile
import traceback

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import (vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader,
                                 vtkXMLUnstructuredGridWriter)

VTK_TETRA = 10
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, run, summary  # noqa: E402


# ---------------------------------------------------------------- meshes
def write_off(vtp, path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(vtp)
    r.Update()
    poly = r.GetOutput()
    pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    tri = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(tri)))
        for p in pts:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in tri:
            f.write("3 %d %d %d\n" % tuple(t))


def read_medit(path):
    """Vertices and tetrahedra (0-based) of a Medit .mesh file, '#' comments skipped."""
    tokens = []
    with open(path) as f:
        for line in f:
            tokens += line.split("#", 1)[0].split()
    points, tets, i = None, None, 0
    while i < len(tokens):
        if tokens[i] == "Vertices":
            n = int(tokens[i + 1])
            points = np.array(tokens[i + 2:i + 2 + 4 * n], dtype=np.float64).reshape(n, 4)[:, :3]
            i += 2 + 4 * n
        elif tokens[i] == "Tetrahedra":
            n = int(tokens[i + 1])
            tets = np.array(tokens[i + 2:i + 2 + 5 * n], dtype=np.int64).reshape(n, 5)[:, :4] - 1
            i += 2 + 5 * n
        else:
            i += 1
    return points, tets


def write_gmsh22(path, points, tets, regions):
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % len(points))
        for i, p in enumerate(points):
            f.write("%d %.17g %.17g %.17g\n" % (i + 1, p[0], p[1], p[2]))
        f.write("$EndNodes\n$Elements\n%d\n" % len(tets))
        for e, (t, r) in enumerate(zip(tets, regions)):
            f.write("%d 4 2 %d %d %d %d %d %d\n" % (e + 1, r, r, t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1))
        f.write("$EndElements\n")


def write_gmsh41(path, points, tets, regions):
    """Points in one volume entity block (as Gmsh does for interior nodes), one
    element block per region; volume entities carry physical groups."""
    ids = sorted(set(regions))
    with open(path, "w") as f:
        f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 0 %d\n" % len(ids))
        for r in ids:
            f.write("%d -1 -1 -1 1 1 1 1 %d 0\n" % (100 + r, r))
        f.write("$EndEntities\n")
        n = len(points)
        f.write("$Nodes\n1 %d 1 %d\n3 %d 0 %d\n" % (n, n, 100 + ids[0], n))
        for i in range(n):
            f.write("%d\n" % (i + 1))
        for p in points:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        f.write("$EndNodes\n$Elements\n%d %d 1 %d\n" % (len(ids), len(tets), len(tets)))
        tag = 1
        for r in ids:
            block = [t for t, s in zip(tets, regions) if s == r]
            f.write("3 %d 4 %d\n" % (100 + r, len(block)))
            for t in block:
                f.write("%d %d %d %d %d\n" % (tag, t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1))
                tag += 1
        f.write("$EndElements\n")


def write_vtu(path, points, tets, regions):
    grid = vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    grid.SetPoints(p)
    cells = vtkCellArray()
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64), deep=True)
    connectivity = numpy_to_vtkIdTypeArray(np.ascontiguousarray(tets.reshape(-1), dtype=np.int64), deep=True)
    cells.SetData(offsets, connectivity)
    grid.SetCells(VTK_TETRA, cells)
    a = numpy_to_vtk(np.asarray(regions, dtype=np.int32), deep=True)
    a.SetName("RegionId")
    grid.GetCellData().AddArray(a)
    w = vtkXMLUnstructuredGridWriter()
    w.SetInputData(grid)
    w.SetFileName(path)
    w.SetDataModeToBinary()
    w.Write()


def read_vtu(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(np.float64) if g.GetPoints() else np.zeros((0, 3))
    conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 4) if g.GetNumberOfCells() else None
    region = g.GetCellData().GetArray("RegionId")
    return g, pts, conn, (vtk_to_numpy(region) if region is not None else None)


def faces(points, tets, regions=None):
    """Boundary faces and interface faces as sets of sorted coordinate triples
    (equal only when bit for bit the same)."""
    local = np.array([[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])
    tri = np.sort(tets[:, local].reshape(-1, 3), axis=1)
    owner = np.repeat(np.arange(len(tets)), 4)
    order = np.lexsort(tri.T[::-1])
    tri, owner = tri[order], owner[order]
    same_next = np.all(tri[1:] == tri[:-1], axis=1)
    single = np.ones(len(tri), dtype=bool)
    single[1:] &= ~same_next
    single[:-1] &= ~same_next

    def key(t):
        return tuple(sorted(tuple(points[v]) for v in t))

    boundary = {key(t) for t in tri[single]}
    interfaces = set()
    if regions is not None:
        for i in np.nonzero(same_next)[0]:
            if regions[owner[i]] != regions[owner[i + 1]]:
                interfaces.add(key(tri[i]))
    return boundary, interfaces


def volumes(points, tets):
    a, b, c, d = (points[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def summary_pair(stdout, label):
    """(before, after) of a summary line 'label  X -> Y'."""
    m = re.search(r"^%s\s+.*?([-0-9.]+)\D*->\s*([-0-9.]+)" % re.escape(label), stdout, re.MULTILINE)
    return (float(m.group(1)), float(m.group(2))) if m else None


# ----------------------------------------------------------------- tests
def test_tetgen_mesh(args, tmp):
    print("--- TetGen -pq1.414 mesh of cube_coarse as Medit .mesh, odtmesh --optimize (defaults)")
    off = os.path.join(tmp, "cube.off")
    write_off(os.path.join(args.data, "cube_coarse.vtp"), off)
    p = run([args.tetgen, "-pq1.414a0.01gQ", off])
    medit = os.path.join(tmp, "cube.1.mesh")
    if not check(p.returncode == 0 and os.path.exists(medit), "tetgen writes a .mesh", p.stderr.strip()):
        return None
    points, tets = read_medit(medit)
    out = os.path.join(tmp, "cube_optimized.vtu")
    p = run([args.odtmesh, "--optimize", medit, "--rounds", "5", "-o", out])
    check(p.returncode == 0, "odtmesh --optimize cube.1.mesh exits 0", p.stderr.strip())
    print(p.stdout)
    ratio = summary_pair(p.stdout, "radius ratio")
    check(ratio is not None and ratio[1] > ratio[0] + 0.02, "summary: the mean radius ratio improves by > 0.02",
          str(ratio))
    _, opoints, otets, _ = read_vtu(out)
    if not check(otets is not None, "the output has tetrahedra"):
        return None
    b_in, _ = faces(points, tets)
    b_out, _ = faces(opoints, otets)
    check(b_in == b_out, "the boundary faces are the input's, bit for bit",
          "%d vs %d, %d in common" % (len(b_out), len(b_in), len(b_in & b_out)))
    v_in, v_out = volumes(points, tets), volumes(opoints, otets)
    check(bool(np.all(v_out > 0)), "every output tet has a positive volume (numpy)")
    check(abs(v_out.sum() - v_in.sum()) <= 1e-12 * v_in.sum(), "the volume is kept (relative 1e-12)",
          "%.15f vs %.15f" % (v_out.sum(), v_in.sum()))
    return points, tets


def test_regions_and_formats(args, tmp, points, tets):
    print("--- two regions, written as Gmsh 2.2, Gmsh 4.1 and .vtu: interfaces kept, one result")
    centroid_x = points[tets].mean(axis=1)[:, 0]
    regions = np.where(centroid_x < 0.0, 3, 8)
    # Gmsh 4.1 lists elements by entity: the same order in every file, so that
    # the three give the same input (the tets' order is the constraints').
    order = np.argsort(regions, kind="stable")
    tets, regions = tets[order], regions[order]
    inputs = {"msh22": os.path.join(tmp, "two.msh22.msh"), "msh41": os.path.join(tmp, "two.msh41.msh"),
              "vtu": os.path.join(tmp, "two.vtu")}
    write_gmsh22(inputs["msh22"], points, tets, regions)
    write_gmsh41(inputs["msh41"], points, tets, regions)
    write_vtu(inputs["vtu"], points, tets, regions)
    _, interfaces_in = faces(points, tets, regions)
    results = {}
    for name, path in inputs.items():
        out = os.path.join(tmp, "two_%s_out.vtu" % name)
        p = run([args.odtmesh, "--optimize", path, "--optimizer", "lbfgs", "-o", out])
        check(p.returncode == 0, "%s: exit 0" % name, p.stderr.strip())
        _, opoints, otets, oregions = read_vtu(out)
        if not check(otets is not None and oregions is not None, "%s: tets and a RegionId array" % name):
            continue
        _, interfaces_out = faces(opoints, otets, oregions)
        check(len(interfaces_in) > 0 and interfaces_in == interfaces_out,
              "%s: the region interfaces are the input's, bit for bit" % name,
              "%d vs %d" % (len(interfaces_out), len(interfaces_in)))
        results[name] = (opoints, otets)
    if len(results) == 3:
        same = all(np.array_equal(results["vtu"][0], r[0]) and np.array_equal(results["vtu"][1], r[1])
                   for r in results.values())
        check(same, "the .msh 2.2, .msh 4.1 and .vtu readers give the same optimised mesh")


def test_errors(args, tmp, medit):
    print("--- errors")
    cases = [
        (["--optimize", medit, "--points", "10", "-o", os.path.join(tmp, "x.vtu")], 2, "--points is a mesher option"),
        (["--optimize", medit, os.path.join(args.data, "cube.vtp"), "-o", os.path.join(tmp, "x.vtu")], 2,
         "one input too many"),
        (["--optimize", os.path.join(tmp, "missing.msh"), "-o", os.path.join(tmp, "x.vtu")], 1, "cannot read"),
        (["--optimize", os.path.join(args.data, "cube.vtp"), "-o", os.path.join(tmp, "x.vtu")], 1,
         "unknown mesh format"),
        (["--region-array", "Phase", os.path.join(args.data, "cube.vtp"), "-o", os.path.join(tmp, "x.vtu")], 2,
         "--region-array needs --optimize"),
    ]
    binary = os.path.join(tmp, "binary.msh")
    with open(binary, "w") as f:
        f.write("$MeshFormat\n4.1 1 8\n")
    cases.append((["--optimize", binary, "-o", os.path.join(tmp, "x.vtu")], 1, "binary Gmsh file"))
    hexes = os.path.join(tmp, "hex.msh")
    with open(hexes, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n")
        for i, p in enumerate([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                               (0, 1, 1)]):
            f.write("%d %g %g %g\n" % ((i + 1,) + p))
        f.write("$EndNodes\n$Elements\n1\n1 5 2 1 1 1 2 3 4 5 6 7 8\n$EndElements\n")
    cases.append((["--optimize", hexes, "-o", os.path.join(tmp, "x.vtu")], 1, "no tetrahedra"))
    for argv, code, message in cases:
        p = run([args.odtmesh] + argv)
        lines = [l for l in p.stderr.splitlines() if l.startswith("odtmesh: error:")]
        check(p.returncode == code and len(lines) == 1 and message in lines[0],
              "%s: exit %d, one error line mentioning '%s'" % (" ".join(argv[:2]), code, message),
              "exit %d, stderr %r" % (p.returncode, p.stderr.strip()))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--odtmesh", required=True)
    parser.add_argument("--tetgen", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--tmp")
    args = parser.parse_args()
    tmp = args.tmp or tempfile.mkdtemp(prefix="odt_optimize_")
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    try:
        mesh = test_tetgen_mesh(args, tmp)
        if mesh is not None:
            test_regions_and_formats(args, tmp, *mesh)
        test_errors(args, tmp, os.path.join(tmp, "cube.1.mesh"))
    except Exception:
        traceback.print_exc()
        check(False, "the test ran to the end")
    return summary()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""odtmesh on broken surfaces (issue 26): --surface-repair, --surface-tolerance
and --repair-only.

    /usr/bin/python3 Testing/Python/test_repair.py --odtmesh PATH/odtmesh --data DATA_DIR [--tmp DIR]

Makes broken surfaces from Data/ (a sphere with holes, an STL soup of a cube
whose faces miss each other by cracks, two interpenetrating spheres, an open
sheet) and checks that the default run meshes them (exit 0, positive
tetrahedra, a 'surface repair' line with the counts and the distance), that
--repair-only writes a closed, manifold surface with the repair's field data,
that --surface-repair off refuses them as before, that an open sheet is a
clean error, and that a valid surface gives the same .vtu with auto as with
off, byte for byte.
"""
import argparse
import os
import re
import shutil
import struct
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter, vtkXMLUnstructuredGridReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, run, summary  # noqa: E402

FAST = ["--points", "300"]


def read_vtp(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    poly = r.GetOutput()
    pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    tris = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    return pts, tris, poly


def write_vtp(pts, tris, path):
    poly = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(pts, dtype=np.float64), deep=True))
    poly.SetPoints(points)
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(tris, dtype=np.int64).ravel(), deep=True))
    poly.SetPolys(cells)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(poly)
    w.Write()


def write_stl(pts, tris, path):
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for i in t:
                f.write(struct.pack("<3f", *pts[i]))
            f.write(b"\0\0")


def read_vtu(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def tet_volumes(mesh):
    pts = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    tets = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4)
    p0, p1, p2, p3 = (pts[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), p3 - p0) / 6.0


def closed_manifold(tris):
    edges = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return bool(np.all(counts == 2))


def repair_line(stdout):
    lines = [l for l in stdout.splitlines() if l.startswith("surface repair")]
    return lines[0] if lines else ""


def make_inputs(data, tmp):
    sphere_pts, sphere_tris, _ = read_vtp(os.path.join(data, "sphere.vtp"))
    c = sphere_pts[sphere_tris].mean(axis=1)
    r = np.linalg.norm(c, axis=1, keepdims=True)
    u = c / r
    keep = (u[:, 2] < 0.9) & (u[:, 0] > -0.8)
    holes = os.path.join(tmp, "holes.vtp")
    write_vtp(sphere_pts, sphere_tris[keep], holes)
    # A cube whose six faces are separate 4 x 4 grids, each with its own rim
    # points off by 1e-5 (cracks), as an STL soup.
    rng = np.random.default_rng(5)
    pts, tris = [], []
    n = 4
    for axis in range(3):
        for side in (0, 1):
            u_, v_ = (axis + 1) % 3, (axis + 2) % 3
            base = len(pts)
            for i in range(n + 1):
                for j in range(n + 1):
                    q = np.zeros(3)
                    q[axis] = 1.0 if side else -1.0
                    q[u_] = -1 + 2.0 * i / n
                    q[v_] = -1 + 2.0 * j / n
                    pts.append(q + rng.uniform(-1e-5, 1e-5, 3))
            for i in range(n):
                for j in range(n):
                    a = base + i * (n + 1) + j
                    b, cc, d = a + n + 1, a + n + 2, a + 1
                    tris += [[a, b, cc], [a, cc, d]] if side else [[a, cc, b], [a, d, cc]]
    soup = os.path.join(tmp, "cracked_cube.stl")
    write_stl(np.array(pts), np.array(tris), soup)
    # Two interpenetrating spheres.
    extent = float(np.max(sphere_pts.max(axis=0) - sphere_pts.min(axis=0)))
    two = os.path.join(tmp, "two_spheres.vtp")
    write_vtp(np.vstack([sphere_pts, sphere_pts + [0.4 * extent, 0, 0]]),
              np.vstack([sphere_tris, sphere_tris + len(sphere_pts)]), two)
    # An open sheet.
    m = 5
    sheet_pts = np.array([[i / m, j / m, 0.0] for i in range(m + 1) for j in range(m + 1)])
    sheet_tris = []
    for i in range(m):
        for j in range(m):
            a = i * (m + 1) + j
            sheet_tris += [[a, a + m + 1, a + m + 2], [a, a + m + 2, a + 1]]
    sheet = os.path.join(tmp, "sheet.vtp")
    write_vtp(sheet_pts, np.array(sheet_tris), sheet)
    return holes, soup, two, sheet


def test_default_meshes(args, tmp, inputs):
    holes, soup, two, _ = inputs
    for name, path, word in (("holes", holes, "holes filled"), ("cracked cube soup", soup, "points merged"),
                             ("two spheres", two, "wrapped")):
        out = os.path.join(tmp, name.replace(" ", "_") + ".vtu")
        p = run([args.odtmesh, path] + FAST + ["-o", out], timeout=300)
        line = repair_line(p.stdout)
        print("  " + line)
        check(p.returncode == 0, "%s: default run exits 0" % name, p.stderr[-400:])
        check(word in line, "%s: the surface repair line says %r" % (name, word), line)
        m = re.search(r"distance ([0-9.e+-]+) of the diagonal", line)
        check(m is not None and float(m.group(1)) <= 1e-3, "%s: distance within the default 1e-3" % name, line)
        if p.returncode == 0:
            v = tet_volumes(read_vtu(out))
            check(len(v) > 0 and bool(np.all(v > 0)), "%s: %d tetrahedra, all positive" % (name, len(v)))
    # Off: refused as before.
    p = run([args.odtmesh, holes, "--surface-repair", "off"] + FAST + ["-o", os.path.join(tmp, "off.vtu")])
    check(p.returncode == 1 and "open surface" in p.stderr, "--surface-repair off: 'open surface' error, exit 1",
          p.stderr[-300:])


def test_repair_only(args, tmp, inputs):
    holes, soup, two, sheet = inputs
    for name, path in (("holes", holes), ("soup", soup), ("two spheres", two)):
        out = os.path.join(tmp, name.replace(" ", "_") + "_repaired.vtp")
        p = run([args.odtmesh, "--repair-only", path, "-o", out], timeout=300)
        check(p.returncode == 0 and os.path.exists(out), "--repair-only %s: exit 0, a .vtp" % name, p.stderr[-300:])
        if p.returncode != 0:
            continue
        pts, tris, poly = read_vtp(out)
        check(closed_manifold(tris), "--repair-only %s: closed and manifold (every edge in two triangles)" % name)
        fd = poly.GetFieldData()
        check(all(fd.GetAbstractArray(a) is not None for a in
                  ("SurfaceRepairs", "HolesFilled", "NonManifoldEdgesResolved", "IntersectionsResolved",
                   "FacesReoriented", "FacesDiscarded", "SurfaceDistance")),
              "--repair-only %s: the repair's field data" % name)
    p = run([args.odtmesh, "--repair-only", sheet, "-o", os.path.join(tmp, "sheet_repaired.vtp")])
    check(p.returncode == 1 and "no volume" in p.stderr, "open sheet: 'encloses no volume' error", p.stderr[-300:])
    p = run([args.odtmesh, "--repair-only", holes, "-o", os.path.join(tmp, "x.vtu")])
    check(p.returncode == 2 and ".vtp" in p.stderr, "--repair-only -o x.vtu: usage error naming .vtp")
    p = run([args.odtmesh, holes, "--surface-tolerance", "0", "-o", os.path.join(tmp, "t.vtu")])
    check(p.returncode == 2 and "--surface-tolerance" in p.stderr, "--surface-tolerance 0: usage error")
    p = run([args.odtmesh, holes, "--surface-repair", "maybe", "-o", os.path.join(tmp, "t.vtu")])
    check(p.returncode == 2 and "--surface-repair" in p.stderr, "--surface-repair maybe: usage error")


def test_valid_identical(args, tmp):
    for name in ("cube_coarse.vtp", "sphere.vtp"):
        outs = []
        for mode in ("off", "auto"):
            out = os.path.join(tmp, "%s_%s.vtu" % (name, mode))
            p = run([args.odtmesh, os.path.join(args.data, name), "--surface-repair", mode] + FAST + ["-o", out])
            check(p.returncode == 0, "%s --surface-repair %s: exit 0" % (name, mode), p.stderr[-300:])
            outs.append(out)
        same = all(os.path.exists(o) for o in outs) and open(outs[0], "rb").read() == open(outs[1], "rb").read()
        check(same, "%s: the same .vtu with auto as with off, byte for byte" % name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--odtmesh", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--tmp")
    args = ap.parse_args()
    if args.tmp:
        shutil.rmtree(args.tmp, ignore_errors=True)
        os.makedirs(args.tmp)
        tmp = args.tmp
    else:
        tmp = tempfile.mkdtemp(prefix="odt-repair-")
    inputs = make_inputs(args.data, tmp)
    test_default_meshes(args, tmp, inputs)
    test_repair_only(args, tmp, inputs)
    test_valid_identical(args, tmp)
    return summary()


if __name__ == "__main__":
    sys.exit(main())

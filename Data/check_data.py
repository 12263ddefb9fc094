#!/usr/bin/python3
"""Verify the files written by Data/generate_data.py.

Usage:
    python3 Data/check_data.py [DATADIR] [--no-pvpython] [--no-regen]

DATADIR defaults to the directory holding this script.  Exits with status 1
if any check fails, 0 otherwise.

Surfaces (.vtp), read back with vtkXMLPolyDataReader:
  * inline binary format (no appended data), triangles only, expected counts
  * no unused, duplicate or degenerate points / triangles
  * every edge shared by exactly 2 triangles with opposite orientation
    (closed, edge-manifold, consistently oriented); every vertex link is a
    single cycle (vertex-manifold); one connected component; Euler
    characteristic 2 (genus 0) or 0 (torus)
  * every vertex lies on the analytic surface; bounds as expected
  * every triangle normal points outward (analytic test); enclosed volume by
    the divergence theorem is positive and matches the analytic volume
  * no self intersections: no two triangles that share no vertex touch or
    intersect (exact separating-axis test), no folded edge-neighbours
  * triangle quality (minimum angle) above a threshold
Density grids (.vti), read back with vtkXMLImageDataReader:
  * dimensions, origin, spacing, array "Density" (float64, 1 component,
    active scalars), values equal to the formula, min / max
Plus: the generator re-run into a temporary directory reproduces the files
byte for byte, and ParaView (pvpython, if installed) reads every file.
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_DOUBLE
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader

HERE = os.path.dirname(os.path.abspath(__file__))
FAILURES = []


def check(cond, msg):
    print("  [%s] %s" % ("ok" if cond else "FAIL", msg))
    if not cond:
        FAILURES.append(msg)
    return cond


# --------------------------------------------------------------------------- #
# Analytic descriptions of the surfaces
# --------------------------------------------------------------------------- #
R_TORUS, r_TORUS = 0.7, 0.3


def on_cube(p):
    return np.abs(np.abs(p).max(axis=1) - 1.0) == 0.0


def normal_ok_cube(c, n):
    a = np.abs(c).argmax(axis=1)
    expect = np.zeros_like(c)
    expect[np.arange(len(c)), a] = np.sign(c[np.arange(len(c)), a])
    return np.einsum("ij,ij->i", n, expect) > 1.0 - 1e-12


def on_lshape(p):
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    inside_closed = ((np.abs(x) <= 1) & (np.abs(y) <= 1) & (np.abs(z) <= 0.5)
                     & ~((x > 0) & (y > 0)))
    on_face = ((np.abs(z) == 0.5) | (x == -1) | (y == -1)
               | ((x == 1) & (y <= 0)) | ((y == 1) & (x <= 0))
               | ((x == 0) & (y >= 0)) | ((y == 0) & (x >= 0)))
    return inside_closed & on_face


def inside_lshape(p):
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    return ((np.abs(x) < 1) & (np.abs(y) < 1) & (np.abs(z) < 0.5)
            & ~((x >= 0) & (y >= 0)))


def normal_ok_lshape(c, n):
    eps = 1e-6
    return inside_lshape(c - eps * n) & ~inside_lshape(c + eps * n)


def on_sphere(p):
    return np.abs(np.linalg.norm(p, axis=1) - 1.0) < 1e-14


def normal_ok_sphere(c, n):
    return np.einsum("ij,ij->i", n, c / np.linalg.norm(c, axis=1)[:, None]) > 0.99


def torus_normal(p):
    rho = np.hypot(p[:, 0], p[:, 1])
    q = p.copy()
    q[:, 0] -= R_TORUS * p[:, 0] / rho
    q[:, 1] -= R_TORUS * p[:, 1] / rho
    return q / np.linalg.norm(q, axis=1)[:, None]


def on_torus(p):
    rho = np.hypot(p[:, 0], p[:, 1])
    return np.abs(np.hypot(rho - R_TORUS, p[:, 2]) - r_TORUS) < 1e-14


def normal_ok_torus(c, n):
    return np.einsum("ij,ij->i", n, torus_normal(c)) > 0.95


def inside_thin_thick(p, tol=0.0):
    """Closed (tol >= 0: grown by tol) or open (tol < 0: shrunk) block + fin."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    block = (np.abs(x) <= 1 + tol) & (np.abs(y) <= 1 + tol) & (np.abs(z) <= 1 + tol)
    fin = ((x >= 1 - abs(tol) if tol < 0 else x >= 1 - tol) & (x <= 2.6 + tol)
           & (np.abs(y) <= 0.8 + tol) & (np.abs(z) <= 0.1 + tol))
    if tol < 0:   # open set: also the interior of the union across the root
        fin = (x > 0.5) & (x < 2.6 + tol) & (np.abs(y) < 0.8 + tol) & (np.abs(z) < 0.1 + tol)
    return block | fin


def on_thin_thick(p):
    return inside_thin_thick(p, 1e-12) & ~inside_thin_thick(p, -1e-12)


def normal_ok_thin_thick(c, n):
    eps = 1e-6
    return inside_thin_thick(c - eps * n, -1e-12) & ~inside_thin_thick(c + eps * n, 1e-12)


def on_cad_cylinder(p):
    """On the side (radius 0.5, |z| < 1) or a cap (|z| = 1, radius <= 0.5)."""
    rho = np.hypot(p[:, 0], p[:, 1])
    return (np.abs(rho - 0.5) < 1e-14) & (np.abs(np.abs(p[:, 2]) - 1.0) < 1e-14)


def normal_ok_cad_cylinder(c, n):
    cap = np.abs(np.abs(c[:, 2]) - 1.0) < 1e-12
    side = ~cap
    ok = np.zeros(len(c), dtype=bool)
    ok[cap] = n[cap, 2] * np.sign(c[cap, 2]) > 0.99
    radial = c[side, :2] / np.hypot(c[side, 0], c[side, 1])[:, None]
    ok[side] = np.einsum("ij,ij->i", n[side, :2], radial) > 0.99
    return ok


SPHERE_VOL = 4.0 / 3.0 * math.pi
TORUS_VOL = 2.0 * math.pi ** 2 * R_TORUS * r_TORUS ** 2

# name: points, triangles, euler, bounds, volume, volume rel. tolerance,
#       must the polyhedral volume be below the analytic one, on-surface test,
#       outward-normal test, minimum allowed triangle angle (degrees)
SURFACES = {
    "cube.vtp": dict(npts=2402, ntri=4800, euler=2, bounds=(-1, 1, -1, 1, -1, 1),
                     vol=8.0, rtol=1e-13, below=False, on=on_cube,
                     normal=normal_ok_cube, min_angle=44.99),
    "cube_coarse.vtp": dict(npts=218, ntri=432, euler=2, bounds=(-1, 1, -1, 1, -1, 1),
                            vol=8.0, rtol=1e-13, below=False, on=on_cube,
                            normal=normal_ok_cube, min_angle=44.99),
    "sphere.vtp": dict(npts=642, ntri=1280, euler=2, bounds=(-1, 1, -1, 1, -1, 1),
                       vol=SPHERE_VOL, rtol=0.02, below=True, on=on_sphere,
                       normal=normal_ok_sphere, min_angle=45.0),
    "lshape.vtp": dict(npts=898, ntri=1792, euler=2, bounds=(-1, 1, -1, 1, -0.5, 0.5),
                       vol=3.0, rtol=1e-13, below=False, on=on_lshape,
                       normal=normal_ok_lshape, min_angle=44.99),
    "torus.vtp": dict(npts=864, ntri=1728, euler=0,
                      # no vertex at the top/bottom of the tube (18 is not a
                      # multiple of 4): |z| <= r sin(2 pi 4/18) = 0.29544
                      bounds=(-1, 1, -1, 1, -r_TORUS * math.sin(2 * math.pi * 4 / 18),
                              r_TORUS * math.sin(2 * math.pi * 4 / 18)),
                      vol=TORUS_VOL, rtol=0.03, below=True, on=on_torus,
                      normal=normal_ok_torus, min_angle=20.0),
    "thin_thick.vtp": dict(npts=630, ntri=1256, euler=2, bounds=(-1, 2.6, -1, 1, -1, 1),
                           vol=8.0 + 1.6 * 1.6 * 0.2, rtol=1e-12, below=False, on=on_thin_thick,
                           normal=normal_ok_thin_thick, min_angle=30.0),
    # Deliberately bad (CAD-export style): every vertex is on a rim, the
    # triangles are slivers; the volume is that of the 48-gon prism.
    "cad_cylinder.vtp": dict(npts=96, ntri=188, euler=2, bounds=None,
                             vol=1.5661508749469142, rtol=1e-12, below=False, on=on_cad_cylinder,
                             normal=normal_ok_cad_cylinder, min_angle=1.5),
}

GRID = dict(dims=(45, 45, 45), origin=(-1.1, -1.1, -1.1), spacing=(0.05, 0.05, 0.05))
VOLUMES = {
    "cube_fig8_density.vti": dict(
        f=lambda x, y, z: (np.exp(-20.0 * (x * x + y * y + z * z))
                           + 0.05 * (np.sin(np.pi * x) * np.sin(np.pi * y)
                                     * np.sin(np.pi * z)) ** 2),
        min=(0.0, 1e-20), max=(1.0 - 1e-12, 1.0 + 1e-12)),
    "sphere_r2_density.vti": dict(
        f=lambda x, y, z: x * x + y * y + z * z,
        min=(0.0, 1e-20), max=(3.63 - 1e-12, 3.63 + 1e-12)),
}


# --------------------------------------------------------------------------- #
def check_xml_format(path):
    with open(path, "rb") as fh:
        text = fh.read()
    check(b"<AppendedData" not in text and b'format="appended"' not in text
          and b'format="binary"' in text,
          "inline binary XML (no appended data)")


def triangle_pairs_touching(P, T, tol):
    """Pairs of triangles sharing no vertex whose closed sets intersect
    (separation <= tol).  Broad phase: bounding boxes; narrow phase: the
    separating axis theorem with the 17 candidate axes for two triangles
    (both normals, 9 edge-edge cross products, 6 in-plane edge normals),
    which is exact for coplanar as well as non-coplanar pairs."""
    V = P[T]                                   # (m, 3, 3)
    lo, hi = V.min(axis=1) - tol, V.max(axis=1) + tol
    cand_i, cand_j = [], []
    m = len(T)
    chunk = 256
    for s in range(0, m, chunk):
        e = min(m, s + chunk)
        ov = np.all((lo[s:e, None, :] <= hi[None, :, :])
                    & (lo[None, :, :] <= hi[s:e, None, :]), axis=2)
        ii, jj = np.nonzero(ov)
        ii = ii + s
        keep = jj > ii
        cand_i.append(ii[keep])
        cand_j.append(jj[keep])
    ci, cj = np.concatenate(cand_i), np.concatenate(cand_j)
    share = (T[ci][:, :, None] == T[cj][:, None, :]).any(axis=(1, 2))
    ci, cj = ci[~share], cj[~share]
    if len(ci) == 0:
        return ci, cj, 0
    A, B = V[ci], V[cj]                        # (k, 3, 3)
    ea = np.roll(A, -1, axis=1) - A            # edges (k, 3, 3)
    eb = np.roll(B, -1, axis=1) - B
    na = np.cross(ea[:, 0], ea[:, 1])
    nb = np.cross(eb[:, 0], eb[:, 1])
    axes = [na, nb]
    axes += [np.cross(ea[:, i], eb[:, j]) for i in range(3) for j in range(3)]
    axes += [np.cross(na, ea[:, i]) for i in range(3)]
    axes += [np.cross(nb, eb[:, i]) for i in range(3)]
    ax = np.stack(axes, axis=1)                # (k, 17, 3)
    length = np.linalg.norm(ax, axis=2)
    valid = length > 1e-14
    ax = ax / np.where(valid, length, 1.0)[:, :, None]
    pa = np.einsum("kad,kvd->kav", ax, A)      # (k, 17, 3)
    pb = np.einsum("kad,kvd->kav", ax, B)
    gap = np.maximum(pb.min(axis=2) - pa.max(axis=2), pa.min(axis=2) - pb.max(axis=2))
    separated = (valid & (gap > tol)).any(axis=1)
    return ci[~separated], cj[~separated], len(ci)


def check_surface(path, spec):
    name = os.path.basename(path)
    print("%s  (%d bytes)" % (name, os.path.getsize(path)))
    if not check(os.path.isfile(path), "file exists"):
        return
    check_xml_format(path)
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    check(pd.GetPoints() is not None and pd.GetPoints().GetDataType() == VTK_DOUBLE,
          "points are float64")
    P = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    npts, ncell = pd.GetNumberOfPoints(), pd.GetNumberOfCells()
    check(npts == spec["npts"], "points: %d (expected %d)" % (npts, spec["npts"]))
    check(ncell == spec["ntri"], "cells: %d (expected %d)" % (ncell, spec["ntri"]))
    check(pd.GetNumberOfVerts() == 0 and pd.GetNumberOfLines() == 0
          and pd.GetNumberOfStrips() == 0 and pd.GetNumberOfPolys() == ncell,
          "only polygons (no verts/lines/strips)")
    types = set(pd.GetCellType(i) for i in range(ncell))
    if not check(types == {VTK_TRIANGLE}, "all cells are triangles"):
        return
    polys = pd.GetPolys()
    off = vtk_to_numpy(polys.GetOffsetsArray())
    conn = vtk_to_numpy(polys.GetConnectivityArray())
    check(np.array_equal(np.diff(off), np.full(ncell, 3)), "offsets consistent")
    T = conn.reshape(-1, 3).astype(np.int64)

    # --- points -----------------------------------------------------------
    used = np.zeros(npts, bool)
    used[T.ravel()] = True
    check(used.all(), "every point is used by a triangle")
    dmin = np.inf
    for s in range(0, npts, 512):
        d = np.linalg.norm(P[s:s + 512, None, :] - P[None, :, :], axis=2)
        d[np.arange(d.shape[0]), np.arange(s, s + d.shape[0])] = np.inf
        dmin = min(dmin, d.min())
    check(dmin > 1e-6, "no duplicate points (min point-point distance %.6g)" % dmin)
    b = (P[:, 0].min(), P[:, 0].max(), P[:, 1].min(), P[:, 1].max(),
         P[:, 2].min(), P[:, 2].max())
    check(spec["bounds"] is None or np.allclose(b, spec["bounds"], atol=1e-12, rtol=0),
          "bounds (%s) == %s" % (", ".join("%.15g" % v for v in b), spec["bounds"]))
    on = spec["on"](P)
    check(on.all(), "all points on the analytic surface (%d off)" % (~on).sum())

    # --- triangles --------------------------------------------------------
    degenerate = (T[:, 0] == T[:, 1]) | (T[:, 1] == T[:, 2]) | (T[:, 0] == T[:, 2])
    check(not degenerate.any(), "no triangle with a repeated vertex")
    key = np.sort(T, axis=1)
    check(len(np.unique(key, axis=0)) == ncell, "no duplicate triangles")
    V = P[T]
    cr = np.cross(V[:, 1] - V[:, 0], V[:, 2] - V[:, 0])
    area2 = np.linalg.norm(cr, axis=1)
    check(area2.min() > 0, "no zero-area triangle (areas %.4g .. %.4g)"
          % (area2.min() / 2, area2.max() / 2))
    n = cr / area2[:, None]
    angles = []
    for k in range(3):
        a = V[:, (k + 1) % 3] - V[:, k]
        c = V[:, (k + 2) % 3] - V[:, k]
        cosang = np.einsum("ij,ij->i", a, c) / np.linalg.norm(a, axis=1) / np.linalg.norm(c, axis=1)
        angles.append(np.degrees(np.arccos(np.clip(cosang, -1, 1))))
    angles = np.array(angles)
    check(angles.min() >= spec["min_angle"],
          "triangle quality: angles %.2f .. %.2f deg (min allowed %.2f)"
          % (angles.min(), angles.max(), spec["min_angle"]))
    elen = np.linalg.norm(np.roll(V, -1, axis=1) - V, axis=2)
    print("         edge lengths %.6g .. %.6g" % (elen.min(), elen.max()))

    # --- topology ---------------------------------------------------------
    directed = {}
    dup_directed = 0
    for t, (a, b_, c) in enumerate(T):
        for e in ((a, b_), (b_, c), (c, a)):
            e = (int(e[0]), int(e[1]))
            if e in directed:
                dup_directed += 1
            directed[e] = t
    unpaired = sum(1 for (a, b_) in directed if (b_, a) not in directed)
    undirected = set((min(a, b_), max(a, b_)) for (a, b_) in directed)
    check(dup_directed == 0 and unpaired == 0 and len(directed) == 3 * ncell
          and 2 * len(undirected) == 3 * ncell,
          "every edge shared by exactly 2 triangles with opposite orientation "
          "(%d edges, %d repeated directed, %d unpaired)"
          % (len(undirected), dup_directed, unpaired))
    # vertex links
    link = [dict() for _ in range(npts)]
    bad_link = 0
    for a, b_, c in T:
        for v, p, q in ((a, b_, c), (b_, c, a), (c, a, b_)):
            if p in link[v]:
                bad_link += 1
            link[v][int(p)] = int(q)
    for v in range(npts):
        lk = link[v]
        if not lk:
            continue
        start = next(iter(lk))
        cur, steps = start, 0
        while True:
            cur = lk.get(cur)
            steps += 1
            if cur is None or cur == start or steps > len(lk):
                break
        if cur != start or steps != len(lk):
            bad_link += 1
    check(bad_link == 0, "every vertex link is a single cycle (vertex-manifold)")
    # connected components (over vertices, via edges)
    adj = [[] for _ in range(npts)]
    for a, b_ in undirected:
        adj[a].append(b_)
        adj[b_].append(a)
    seen = np.zeros(npts, bool)
    ncomp = 0
    for s in range(npts):
        if seen[s]:
            continue
        ncomp += 1
        stack = [s]
        seen[s] = True
        while stack:
            u = stack.pop()
            for w in adj[u]:
                if not seen[w]:
                    seen[w] = True
                    stack.append(w)
    check(ncomp == 1, "one connected component (%d)" % ncomp)
    chi = npts - len(undirected) + ncell
    check(chi == spec["euler"], "Euler characteristic V-E+F = %d (expected %d)"
          % (chi, spec["euler"]))

    # --- orientation and volume ------------------------------------------
    cen = V.mean(axis=1)
    nok = spec["normal"](cen, n)
    check(nok.all(), "all triangle normals point outward (%d wrong)" % (~nok).sum())
    vol = np.einsum("ij,ij->i", V[:, 0], np.cross(V[:, 1], V[:, 2])).sum() / 6.0
    rel = vol / spec["vol"] - 1.0
    ok = vol > 0 and abs(rel) <= spec["rtol"] and (not spec["below"] or vol < spec["vol"])
    check(ok, "volume (divergence theorem) %.15g vs analytic %.15g: rel. diff %+.3e "
          "(tolerance %.0e%s)" % (vol, spec["vol"], rel, spec["rtol"],
                                  ", polyhedron must be smaller" if spec["below"] else ""))

    # --- self intersection ----------------------------------------------
    scale = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    bi, bj, tested = triangle_pairs_touching(P, T, 1e-9 * scale)
    check(len(bi) == 0, "no self intersection: %d vertex-disjoint triangle pairs with "
          "overlapping boxes tested, %d touch/intersect" % (tested, len(bi)))
    ea, eb = [], []
    for (a, b_), t in directed.items():
        if a < b_ and (b_, a) in directed:
            ea.append(t)
            eb.append(directed[(b_, a)])
    dots = np.einsum("ij,ij->i", n[ea], n[eb])
    check(dots.min() > -1.0 + 1e-6, "no folded edges (min normal dot across an edge %.4f, "
          "max dihedral bend %.2f deg)" % (dots.min(), np.degrees(np.arccos(np.clip(dots.min(), -1, 1)))))


def check_volume(path, spec):
    name = os.path.basename(path)
    print("%s  (%d bytes)" % (name, os.path.getsize(path)))
    if not check(os.path.isfile(path), "file exists"):
        return
    check_xml_format(path)
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    dims = img.GetDimensions()
    check(tuple(dims) == GRID["dims"], "dimensions %s" % (tuple(dims),))
    check(np.allclose(img.GetOrigin(), GRID["origin"], atol=1e-15, rtol=0),
          "origin %s" % (img.GetOrigin(),))
    check(np.allclose(img.GetSpacing(), GRID["spacing"], atol=1e-15, rtol=0),
          "spacing %s" % (img.GetSpacing(),))
    bnd = img.GetBounds()
    check(np.allclose(bnd, (-1.1, 1.1) * 3, atol=1e-12, rtol=0),
          "bounds (%s)" % ", ".join("%.15g" % v for v in bnd))
    pdata = img.GetPointData()
    names = [pdata.GetArrayName(i) for i in range(pdata.GetNumberOfArrays())]
    check(names == ["Density"], "point arrays %s" % names)
    arr = pdata.GetArray("Density")
    if not check(arr is not None, "array 'Density' present"):
        return
    sc = pdata.GetScalars()
    check(sc is not None and sc.GetName() == "Density", "'Density' is the active scalars")
    check(arr.GetDataType() == VTK_DOUBLE and arr.GetNumberOfComponents() == 1,
          "float64, 1 component")
    vals = vtk_to_numpy(arr)
    check(len(vals) == np.prod(GRID["dims"]), "%d values" % len(vals))
    # point coordinates independently, through VTK's own index -> point map
    nx, ny, nz = dims
    o, h = img.GetOrigin(), img.GetSpacing()
    idx = np.arange(len(vals))
    x = o[0] + (idx % nx) * h[0]
    y = o[1] + ((idx // nx) % ny) * h[1]
    z = o[2] + (idx // (nx * ny)) * h[2]
    for pid in (0, 1, nx, nx * ny, len(vals) // 2, len(vals) - 1):
        p = img.GetPoint(pid)
        if not np.allclose(p, (x[pid], y[pid], z[pid]), atol=1e-15, rtol=0):
            check(False, "point %d coordinates" % pid)
    err = np.abs(vals - spec["f"](x, y, z)).max()
    check(err < 1e-13, "values match the formula (max abs err %.3g)" % err)
    lo, hi = vals.min(), vals.max()
    check(spec["min"][0] <= lo <= spec["min"][1], "min %.6g in [%g, %g]" % ((lo,) + spec["min"]))
    check(spec["max"][0] <= hi <= spec["max"][1], "max %.15g in [%.15g, %.15g]"
          % ((hi,) + spec["max"]))
    rmin, rmax = arr.GetRange()
    check(rmin == lo and rmax == hi, "vtkDataArray range agrees (%.6g, %.15g)" % (rmin, rmax))


def check_regeneration(datadir):
    print("determinism")
    sys.path.insert(0, HERE)
    sys.dont_write_bytecode = True     # leave no __pycache__ in Data/
    import generate_data   # noqa: E402
    tmp = tempfile.mkdtemp(prefix="odt_data_")
    try:
        saved = sys.stdout
        sys.stdout = open(os.devnull, "w")
        try:
            generate_data.main(["generate_data.py", tmp])
        finally:
            sys.stdout.close()
            sys.stdout = saved
        regenerated = sorted(list(SURFACES) + list(VOLUMES))
        if os.path.exists(os.path.join(tmp, "bracket.stl")):  # needs gmsh (python3-gmsh)
            regenerated.append("bracket.stl")
        for name in regenerated:
            with open(os.path.join(tmp, name), "rb") as f1, \
                    open(os.path.join(datadir, name), "rb") as f2:
                check(f1.read() == f2.read(), "re-generated %s is byte-identical" % name)
    finally:
        shutil.rmtree(tmp)


PV_SCRIPT = r"""
import sys
from paraview.simple import XMLPolyDataReader, XMLImageDataReader
for f in sys.argv[1:]:
    r = (XMLPolyDataReader if f.endswith('.vtp') else XMLImageDataReader)(FileName=[f])
    r.UpdatePipeline()
    info = r.GetDataInformation()
    print('PV %s %d %d' % (f, info.GetNumberOfPoints(), info.GetNumberOfCells()))
"""


def check_paraview(datadir):
    print("ParaView")
    pv = shutil.which("pvpython")
    if pv is None:
        print("  [skip] pvpython not found")
        return
    files = [os.path.join(datadir, n) for n in list(SURFACES) + list(VOLUMES)]
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as fh:
        fh.write(PV_SCRIPT)
        script = fh.name
    try:
        res = subprocess.run([pv, script] + files, capture_output=True, text=True, timeout=300)
    finally:
        os.unlink(script)
    got = {}
    for line in res.stdout.splitlines():
        if line.startswith("PV "):
            _, f, np_, nc = line.split()
            got[os.path.basename(f)] = (int(np_), int(nc))
    check(res.returncode == 0, "pvpython exit status %d" % res.returncode)
    for name, spec in SURFACES.items():
        check(got.get(name) == (spec["npts"], spec["ntri"]),
              "ParaView reads %s: points, cells = %s" % (name, got.get(name)))
    for name in VOLUMES:
        d = GRID["dims"]
        exp = (d[0] * d[1] * d[2], (d[0] - 1) * (d[1] - 1) * (d[2] - 1))
        check(got.get(name) == exp, "ParaView reads %s: points, cells = %s" % (name, got.get(name)))
    if res.returncode != 0:
        print(res.stderr[-2000:])


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    datadir = args[0] if args else HERE
    print("checking data in %s" % datadir)
    for name, spec in SURFACES.items():
        check_surface(os.path.join(datadir, name), spec)
    for name, spec in VOLUMES.items():
        check_volume(os.path.join(datadir, name), spec)
    if "--no-regen" not in argv:
        check_regeneration(datadir)
    if "--no-pvpython" not in argv:
        check_paraview(datadir)
    print()
    if FAILURES:
        print("FAILED: %d check(s)" % len(FAILURES))
        for f in FAILURES:
            print("  - " + f)
        return 1
    print("ALL CHECKS PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/python3
"""Small helpers for the README pictures: tetrahedron quality with numpy,
.vtu reading/writing (inline binary, see Data/README.md), and a TetGen
comparison mesh of the same surface.

Library use (histograms.py imports it):
    P, T, cells = read_vtu("mesh.vtu")
    q = tet_quality(P, T)      # dict: RadiusRatio, Dihedral (N x 6), ...

Command line (make_pictures.sh uses it):
    /usr/bin/python3 mesh_tools.py tetgen SURFACE.vtp OUT.vtu --target-vertices N
        runs `tetgen -pq1.414a<V>` with a few values of V until the vertex count
        is within --tolerance of N, and converts the best .node/.ele to OUT.vtu
        with RadiusRatio, MinDihedralAngle, MaxDihedralAngle, Volume per cell.
    /usr/bin/python3 mesh_tools.py stats MESH.vtu [MESH.vtu ...]
        prints vertices, tets, mean/min radius ratio, min/max dihedral angle.

Use Debian's /usr/bin/python3 (vtkmodules from python3-paraview, numpy).
"""

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import (vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader,
                                 vtkXMLUnstructuredGridWriter)

# The 6 edges of a tet as (i, j, k, l): edge ij, opposite edge kl. The dihedral
# angle at edge ij is between the faces opposite k and opposite l.
_EDGES = ((0, 1, 2, 3), (0, 2, 1, 3), (0, 3, 1, 2), (1, 2, 0, 3), (1, 3, 0, 2), (2, 3, 0, 1))


# ----------------------------------------------------------------------------
# quality
def tet_quality(points, tets):
    """Per-tet quality of the tets (N x 4 int) over points (M x 3).

    Returns a dict of numpy arrays:
      Volume       signed volume (positive for VTK's orientation)
      RadiusRatio  3 r / R (1 for the regular tet, 0 for a flat one)
      Dihedral     N x 6 dihedral angles in degrees
      MinDihedralAngle, MaxDihedralAngle  per tet, degrees
    """
    X = np.asarray(points, dtype=np.float64)[np.asarray(tets, dtype=np.int64)]  # N x 4 x 3
    v0 = X[:, 0]
    a, b, c = X[:, 1] - v0, X[:, 2] - v0, X[:, 3] - v0
    bxc, cxa, axb = np.cross(b, c), np.cross(c, a), np.cross(a, b)
    det = np.einsum("ij,ij->i", a, bxc)          # 6 V
    vol = det / 6.0

    # Face normals (length = 2 area), face k opposite vertex k, oriented inward
    # (towards vertex k).
    normals = np.empty((len(X), 4, 3))
    for k in range(4):
        f = [i for i in range(4) if i != k]
        n = np.cross(X[:, f[1]] - X[:, f[0]], X[:, f[2]] - X[:, f[0]])
        s = np.sign(np.einsum("ij,ij->i", n, X[:, k] - X[:, f[0]]))
        s[s == 0] = 1.0
        normals[:, k] = n * s[:, None]
    twice_area = np.linalg.norm(normals, axis=2)             # N x 4
    unit = normals / np.maximum(twice_area, 1e-300)[:, :, None]

    dihedral = np.empty((len(X), 6))
    for e, (_, _, k, l) in enumerate(_EDGES):
        cosang = -np.einsum("ij,ij->i", unit[:, k], unit[:, l])
        dihedral[:, e] = np.degrees(np.arccos(np.clip(cosang, -1.0, 1.0)))

    # inradius r = 3V / total area; circumradius R = |a^2 (b x c) + b^2 (c x a)
    # + c^2 (a x b)| / (2 |det|)
    area = 0.5 * twice_area.sum(axis=1)
    r = 3.0 * np.abs(vol) / np.maximum(area, 1e-300)
    num = (np.einsum("ij,ij->i", a, a)[:, None] * bxc + np.einsum("ij,ij->i", b, b)[:, None] * cxa
           + np.einsum("ij,ij->i", c, c)[:, None] * axb)
    with np.errstate(divide="ignore", invalid="ignore"):
        R = np.linalg.norm(num, axis=1) / (2.0 * np.abs(det))
        rr = np.where(np.abs(det) > 0, 3.0 * r / R, 0.0)
    return {"Volume": vol, "RadiusRatio": np.clip(rr, 0.0, 1.0), "Dihedral": dihedral,
            "MinDihedralAngle": dihedral.min(axis=1), "MaxDihedralAngle": dihedral.max(axis=1)}


def summary(points, tets, radius_ratio=None, dihedral=None):
    """Numbers printed for a mesh: vertices (used by a tet), tets, quality."""
    q = None
    if radius_ratio is None or dihedral is None:
        q = tet_quality(points, tets)
    rr = q["RadiusRatio"] if radius_ratio is None else radius_ratio
    dh = q["Dihedral"] if dihedral is None else dihedral
    return {"vertices": int(len(np.unique(np.asarray(tets)))), "tets": int(len(tets)),
            "mean_rr": float(np.mean(rr)), "min_rr": float(np.min(rr)),
            "min_dihedral": float(np.min(dh)), "max_dihedral": float(np.max(dh)),
            "below10": int(np.count_nonzero(np.min(dh, axis=1) < 10.0))}


def format_summary(label, s):
    return (f"{label:<16s} {s['vertices']:7d} vertices {s['tets']:8d} tets   "
            f"radius ratio mean {s['mean_rr']:.4f} min {s['min_rr']:.4f}   "
            f"dihedral min {s['min_dihedral']:6.2f} max {s['max_dihedral']:6.2f} deg   "
            f"tets < 10 deg: {s['below10']}")


# ----------------------------------------------------------------------------
# I/O
def read_vtu(path):
    """(points M x 3, tets N x 4, {cell array name: numpy array}) of a .vtu.
    Only the tetrahedra are returned (other cells are ignored)."""
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no such file: {path}")
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    ug = r.GetOutput()
    if ug is None or ug.GetNumberOfPoints() == 0:
        raise RuntimeError(f"{path}: no points read (corrupt file, or appended-mode XML "
                           "on Debian 12's expat?)")
    P = vtk_to_numpy(ug.GetPoints().GetData()).astype(np.float64)
    conn = vtk_to_numpy(ug.GetCells().GetConnectivityArray()).astype(np.int64)
    offs = vtk_to_numpy(ug.GetCells().GetOffsetsArray()).astype(np.int64)
    types = vtk_to_numpy(ug.GetCellTypesArray())
    sel = np.nonzero(types == VTK_TETRA)[0]
    T = np.stack([conn[offs[sel] + i] for i in range(4)], axis=1) if len(sel) else np.zeros((0, 4), np.int64)
    cells = {}
    cd = ug.GetCellData()
    for i in range(cd.GetNumberOfArrays()):
        arr = cd.GetArray(i)
        if arr is not None and arr.GetName():
            cells[arr.GetName()] = vtk_to_numpy(arr)[sel]
    return P, T, cells


def write_vtu(path, points, tets, cell_arrays=None):
    """Write tets as a .vtu in inline binary mode (never appended: Debian 12's
    expat breaks ParaView 5.11's readers on appended data)."""
    P = np.ascontiguousarray(points, dtype=np.float64)
    T = np.ascontiguousarray(tets, dtype=np.int64)
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(P, deep=True))
    offsets = numpy_to_vtk(np.arange(0, 4 * len(T) + 1, 4, dtype=np.int64), deep=True)
    conn = numpy_to_vtk(T.ravel(), deep=True)
    ca = vtkCellArray()
    ca.SetData(offsets, conn)
    ug = vtkUnstructuredGrid()
    ug.SetPoints(pts)
    ug.SetCells(VTK_TETRA, ca)
    for name, values in (cell_arrays or {}).items():
        a = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=True)
        a.SetName(name)
        ug.GetCellData().AddArray(a)
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(ug)
    w.SetDataModeToBinary()          # inline base64, NOT appended
    w.SetCompressorTypeToZLib()
    w.SetHeaderTypeToUInt64()
    w.SetByteOrderToLittleEndian()
    if w.Write() != 1:
        raise RuntimeError("failed to write " + path)


def read_surface(path):
    """(points, triangles) of a triangle .vtp."""
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    if pd is None or pd.GetNumberOfPoints() == 0:
        raise RuntimeError(f"{path}: no points read")
    P = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    conn = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).astype(np.int64)
    offs = vtk_to_numpy(pd.GetPolys().GetOffsetsArray()).astype(np.int64)
    if not np.all(np.diff(offs) == 3):
        raise RuntimeError(f"{path}: not a triangle surface")
    return P, conn.reshape(-1, 3)


def write_smesh(path, points, tris):
    """TetGen .smesh (a PLC: nodes and facets, no holes, no regions)."""
    with open(path, "w") as f:
        f.write(f"# surface for tetgen\n{len(points)} 3 0 0\n")
        for i, p in enumerate(points):
            f.write(f"{i} {p[0]!r} {p[1]!r} {p[2]!r}\n")
        f.write(f"{len(tris)} 0\n")
        for t in tris:
            f.write(f"3 {t[0]} {t[1]} {t[2]}\n")
        f.write("0\n0\n")


def read_tetgen(base):
    """(points, tets) of TetGen's base.node / base.ele (any index base)."""
    with open(base + ".node") as f:
        rows = [l.split("#")[0].split() for l in f]
    rows = [r for r in rows if r]
    n, dim = int(rows[0][0]), int(rows[0][1])
    nodes = np.array([[float(x) for x in r[: 1 + dim]] for r in rows[1: 1 + n]])
    first = int(nodes[0, 0])
    P = nodes[:, 1:4]
    with open(base + ".ele") as f:
        rows = [l.split("#")[0].split() for l in f]
    rows = [r for r in rows if r]
    m, npt = int(rows[0][0]), int(rows[0][1])
    if npt != 4:
        raise RuntimeError(f"{base}.ele: {npt} nodes per tet (only linear tets supported)")
    T = np.array([[int(x) for x in r[1:5]] for r in rows[1: 1 + m]], dtype=np.int64) - first
    return P, T


def orient_and_quality(P, T):
    """Swap two vertices of negatively oriented tets (VTK wants positive
    volume); return (T, cell arrays)."""
    q = tet_quality(P, T)
    neg = q["Volume"] < 0
    if np.any(neg):
        T = T.copy()
        T[neg, 0], T[neg, 1] = T[neg, 1].copy(), T[neg, 0].copy()
        q = tet_quality(P, T)
    cells = {"RadiusRatio": q["RadiusRatio"], "MinDihedralAngle": q["MinDihedralAngle"],
             "MaxDihedralAngle": q["MaxDihedralAngle"], "Volume": q["Volume"]}
    return T, cells, q


def surface_volume(P, tris):
    X = P[tris]
    return abs(np.einsum("ij,ij->i", X[:, 0], np.cross(X[:, 1], X[:, 2])).sum() / 6.0)


# ----------------------------------------------------------------------------
# TetGen comparison
def tetgen_mesh(surface, out_vtu, target_vertices, radius_edge=1.414, tries=8,
                tolerance=0.02, preserve_boundary=False, tetgen="tetgen", verbose=True):
    """Run `tetgen -pq<radius_edge>a<V>` on surface with a few V until the
    vertex count is within tolerance of target_vertices; write the closest
    mesh to out_vtu. preserve_boundary adds -Y (no Steiner points on the
    surface, as in our mesher). Returns (summary dict, V, switches)."""
    exe = shutil.which(tetgen)
    if exe is None:
        raise RuntimeError("the tetgen program is not installed (Debian package 'tetgen')")
    P, tris = read_surface(surface)
    vol = surface_volume(P, tris)
    nb = len(P)
    # A quality mesh has ~6 tets per vertex and TetGen's tets average about a
    # third of the volume bound: first guess, then a secant step in log-log.
    V = min(3.0 * vol / (6.0 * max(target_vertices - 0.5 * nb, 1)), vol)
    best = None
    history = []
    with tempfile.TemporaryDirectory(prefix="tetgen_") as tmp:
        base = os.path.join(tmp, "s")
        write_smesh(base + ".smesh", P, tris)
        for attempt in range(tries):
            sw = f"-p{'Y' if preserve_boundary else ''}q{radius_edge:g}a{V:.6g}Q"
            for ext in (".1.node", ".1.ele", ".1.face", ".1.edge"):
                if os.path.exists(base + ext):
                    os.remove(base + ext)
            res = subprocess.run([exe, sw, base + ".smesh"], capture_output=True, text=True)
            if res.returncode != 0 or not os.path.exists(base + ".1.ele"):
                raise RuntimeError(f"tetgen {sw} failed (status {res.returncode}): "
                                   f"{(res.stdout + res.stderr).strip()[-300:]}")
            Pt, Tt = read_tetgen(base + ".1")
            n = len(Pt)
            history.append((V, n))
            if verbose:
                print(f"  tetgen {sw[:-1]:<24s} -> {n} vertices, {len(Tt)} tets", flush=True)
            if best is None or abs(n - target_vertices) < abs(best[1] - target_vertices):
                best = (V, n, Pt, Tt, sw[:-1])
            if abs(n - target_vertices) <= tolerance * target_vertices:
                break
            # next V: bisect (in log V) once the target is bracketed -- TetGen's
            # count is not continuous in V: below some V it splits every
            # boundary triangle at once -- else a secant step on log(n - nb)
            # against log V (slope ~ -1 at first)
            above = [h for h in history if h[1] > target_vertices]    # V too small
            below = [h for h in history if h[1] < target_vertices]    # V too large
            if above and below:
                v_small = max(h[0] for h in above)
                v_large = min(h[0] for h in below)
                if v_large / v_small < 1.002:
                    break
                V = math.sqrt(v_small * v_large)
                continue
            if len(history) >= 2 and history[-1][1] == history[-2][1]:
                break          # V no longer matters (the surface alone sets the mesh)
            if len(history) >= 2:
                (V1, n1), (V2, n2) = history[-2], history[-1]
                slope = (math.log(max(n2 - nb, 1)) - math.log(max(n1 - nb, 1))) / (math.log(V2) - math.log(V1))
                slope = min(max(slope, -2.0), -0.3)
            else:
                slope = -1.0
            V = V * math.exp((math.log(max(target_vertices - nb, 1)) - math.log(max(n - nb, 1))) / slope)
    V, n, Pt, Tt, sw = best
    if verbose and abs(n - target_vertices) > tolerance * target_vertices:
        above = sorted(h[1] for h in history if h[1] > target_vertices)
        below = sorted(h[1] for h in history if h[1] < target_vertices)
        if above and below:
            print(f"  note: TetGen's vertex count jumps from {below[-1]} to {above[0]} "
                  f"between a{max(h[0] for h in history if h[1] > target_vertices):.6g} and "
                  f"a{min(h[0] for h in history if h[1] < target_vertices):.6g} "
                  "(it refines the surface triangles); the closest mesh is kept")
    Tt, cells, q = orient_and_quality(Pt, Tt)
    write_vtu(out_vtu, Pt, Tt, cells)
    return summary(Pt, Tt, q["RadiusRatio"], q["Dihedral"]), V, sw


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("tetgen", help="TetGen quality mesh of a .vtp with about N vertices")
    t.add_argument("surface")
    t.add_argument("out")
    t.add_argument("--target-vertices", type=int, required=True)
    t.add_argument("--radius-edge", type=float, default=1.414)
    t.add_argument("--tries", type=int, default=8)
    t.add_argument("--preserve-boundary", action="store_true",
                   help="add -Y: TetGen may not split the surface triangles")
    t.add_argument("--tolerance", type=float, default=0.02)
    t.add_argument("--label", default="TetGen")
    s = sub.add_parser("stats", help="quality summary of .vtu meshes")
    s.add_argument("meshes", nargs="+", metavar="[LABEL=]MESH.vtu")
    s.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = ap.parse_args(argv)
    try:
        if args.cmd == "tetgen":
            summ, V, sw = tetgen_mesh(args.surface, args.out, args.target_vertices,
                                      args.radius_edge, args.tries, args.tolerance,
                                      args.preserve_boundary)
            print(f"  chosen: tetgen {sw}  (target {args.target_vertices} vertices)")
            print(format_summary(args.label, summ))
        else:
            if args.markdown:
                print("| mesh | vertices | tets | mean 3r/R | min 3r/R | min dihedral | max dihedral | tets < 10° |")
                print("|---|---:|---:|---:|---:|---:|---:|---:|")
            for m in args.meshes:
                label, path = m.split("=", 1) if "=" in m else (os.path.basename(m), m)
                P, T, cells = read_vtu(path)
                q = tet_quality(P, T)
                s = summary(P, T, q["RadiusRatio"], q["Dihedral"])
                if args.markdown:
                    print(f"| {label} | {s['vertices']} | {s['tets']} | {s['mean_rr']:.3f} | {s['min_rr']:.3f} "
                          f"| {s['min_dihedral']:.1f}° | {s['max_dihedral']:.1f}° | {s['below10']} |")
                else:
                    print(format_summary(label, s))
    except (RuntimeError, OSError) as e:
        print(f"mesh_tools: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

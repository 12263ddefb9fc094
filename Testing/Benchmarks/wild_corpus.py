# SPDX-License-Identifier: BSD-3-Clause
"""Surfaces from the wild: odtmesh, TetGen and fTetWild on a corpus of public test models (issues 26 and 34).

    /usr/bin/python3 Testing/Benchmarks/wild_corpus.py --corpus ../corpus/MANIFEST.tsv \\
        --odtmesh build/bin/odtmesh [--tetgen /usr/bin/tetgen] [--ftetwild-python VENV/bin/python] \\
        [--timeout 120] [--jobs 1] [--only NAME[,NAME...]] [--tools odtmesh,odtmesh-repair,tetgen,ftetwild] \\
        [--out table.md] [--csv table.csv] [--keep DIR]

The corpus is a tab-separated MANIFEST with a header line; the columns this
script reads are `name` and `file` (a path relative to the MANIFEST's folder
or absolute; .obj, .off, .stl or .ply triangles or polygons). The models are
not in the repository: Testing/Benchmarks/make_corpus.py rebuilds them and
the MANIFEST from public repositories at recorded commits; see
docs/benchmarks.md, "Surfaces from the wild: the corpus", for where each
comes from and under which licence.

For each model, in the same run and one process at a time (--jobs 1, the
machine is shared), each tool runs in its own subprocess under --timeout:
- `odtmesh`: `odtmesh MODEL -o out.mesh` with every setting at its default;
- `odtmesh-repair`: the same with `--surface-repair auto`, only when the
  binary's --help lists --surface-repair (issue 26);
- `tetgen`: the Debian `tetgen` program, `tetgen -pq1.2` (--tetgen-switches)
  on the model written as OFF; its refusal message is recorded;
- `ftetwild`: fTetWild through the `pytetwild` wheel from PyPI, at its
  defaults (edge length diagonal/20, envelope 1e-3 of the diagonal), one
  thread, in the Python given by --ftetwild-python (a venv with pytetwild
  and numpy). Only pytetwild's compiled module is loaded, so pyvista, which
  its package __init__ imports, is not needed.

Measured per run (each figure from this one run, computed here from the
output tets, not taken from the tool's own report):
- success (exit status 0 and a non-empty tet mesh), wall time, CPU time
  (user + system, all threads; os.wait4's rusage) and peak resident memory
  of the subprocess (VmHWM polled from /proc while it runs, not ru_maxrss:
  see Testing/Python/odt_bounded_run.py). --timeout counts CPU seconds (read from /proc while it
  runs), so that a loaded shared machine does not turn work into timeouts;
  the wall clock is capped at --wall-factor times it;
- vertices, tets, minimum and maximum dihedral angle, the mean radius ratio
  3r/R (the project's convention, 1 for the regular tet), tets below 10°,
  and "free" tets below 15° (a vertex not on the output boundary: the
  improvement can move it; a tet with four boundary vertices is "locked");
- the distance from the input's points to the output boundary (the faces
  of exactly one tet), relative to the input's bounding-box diagonal, max
  and 99th percentile, twice: over all input points ("all") and over the
  input points that are not inside the output solid ("lost": material that
  the output does not cover). The second is issue 26 item 4's rule "faces
  that end up inside the solid are not counted": a point of an inner shell
  or a fin lies inside the output and is left out; a point of a cut-off
  thin part lies outside it and counts. What it cannot tell apart: a bump of
  the input that the output fills over (inside, so not counted).
  Distances are exact point-triangle distances to candidate triangles (the
  16 nearest triangle centroids and the triangles around the 4 nearest
  boundary vertices, scipy's cKDTree): an upper bound of the true distance,
  equal to it unless a far larger triangle is nearer. Inside means: in one
  of the 32 output tets with nearest centroids (barycentric test).
Prints a Markdown table (--out) and writes a CSV (--csv).
"""
import argparse
import csv
import glob
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import odt_bounded_run  # noqa: E402

try:
    from scipy.spatial import cKDTree
except ImportError:  # pragma: no cover
    cKDTree = None

FREE_SLIVER_DEGREES = 15.0  # the sliver perturber's and the improvement's bound (issue 12's targets)


# ----------------------------------------------------------------------------------------------------------------
# Reading and writing triangle surfaces (no VTK: plain /usr/bin/python3 with numpy)

def _triangulate(polys):
    """Fan triangulation of polygons (lists of indices)."""
    tris = []
    for p in polys:
        for i in range(1, len(p) - 1):
            tris.append((p[0], p[i], p[i + 1]))
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def read_obj(path):
    verts, polys = [], []
    with open(path, "r", errors="replace") as f:
        text = f.read().replace("\\\r\n", " ").replace("\\\n", " ")  # continued lines
        for line in text.splitlines():
            if line.startswith("v "):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                idx = []
                for tok in line.split()[1:]:
                    i = int(tok.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(verts) + i)
                polys.append(idx)
    return np.array(verts, dtype=np.float64).reshape(-1, 3), _triangulate(polys)


def _tokens(path):
    with open(path, "r", errors="replace") as f:
        for line in f:
            line = line.split("#", 1)[0]
            for tok in line.split():
                yield tok


def read_off(path):
    it = _tokens(path)
    head = next(it)
    if head.upper() != "OFF":
        nv = int(head[3:]) if len(head) > 3 else int(next(it))
    else:
        nv = int(next(it))
    nf = int(next(it))
    next(it)
    verts = np.array([[float(next(it)) for _ in range(3)] for _ in range(nv)], dtype=np.float64).reshape(-1, 3)
    polys = []
    for _ in range(nf):
        n = int(next(it))
        polys.append([int(next(it)) for _ in range(n)])
    return verts, _triangulate(polys)


def read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) >= 84:
        n = struct.unpack("<I", data[80:84])[0]
        if 84 + 50 * n == len(data):
            rec = np.frombuffer(data[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
            pts = rec["v"].reshape(-1, 3).astype(np.float64)
            return pts, np.arange(len(pts)).reshape(-1, 3)
    pts = [[float(x) for x in line.split()[1:4]] for line in data.decode("ascii", "replace").splitlines()
           if line.strip().startswith("vertex")]
    pts = np.array(pts, dtype=np.float64).reshape(-1, 3)
    return pts, np.arange(len(pts)).reshape(-1, 3)


_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
              "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
              "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply(path):
    """PLY, ASCII or binary: the vertex x y z and the face index lists (other elements skipped)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header") + len(b"end_header")
    while data[end:end + 1] in (b"\r", b"\n"):
        end += 1
        if data[end - 1:end] == b"\n":
            break
    header = data[:end].decode("ascii", "replace").split("\n")
    fmt, elements = "ascii", []
    for line in header:
        w = line.split()
        if not w:
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append([w[1], int(w[2]), []])
        elif w[0] == "property":
            elements[-1][2].append(w[1:])
    verts, tris = None, None
    if fmt == "ascii":
        lines = iter(data[end:].decode("ascii", "replace").split("\n"))
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                line = next(lines)
                while not line.strip():
                    line = next(lines)
                rows.append(line.split())
            if name == "vertex":
                names = [p[-1] for p in props]
                cols = [names.index(c) for c in ("x", "y", "z")]
                verts = np.array([[float(r[c]) for c in cols] for r in rows], dtype=np.float64).reshape(-1, 3)
            elif name == "face":
                tris = _triangulate([[int(x) for x in r[1:1 + int(r[0])]] for r in rows])
        return verts, tris
    endian = "<" if fmt == "binary_little_endian" else ">"
    pos = end
    for name, count, props in elements:
        if all(p[0] != "list" for p in props):
            dt = np.dtype([(p[1], endian + _PLY_TYPES[p[0]]) for p in props])
            arr = np.frombuffer(data, dtype=dt, count=count, offset=pos)
            pos += dt.itemsize * count
            if name == "vertex":
                verts = np.stack([arr["x"], arr["y"], arr["z"]], axis=1).astype(np.float64)
            continue
        polys = []
        for _ in range(count):
            face = None
            for p in props:
                if p[0] == "list":
                    ct, it = np.dtype(endian + _PLY_TYPES[p[1]]), np.dtype(endian + _PLY_TYPES[p[2]])
                    n = int(np.frombuffer(data, dtype=ct, count=1, offset=pos)[0])
                    pos += ct.itemsize
                    vals = np.frombuffer(data, dtype=it, count=n, offset=pos)
                    pos += it.itemsize * n
                    if p[-1] in ("vertex_indices", "vertex_index"):
                        face = [int(x) for x in vals]
                else:
                    pos += np.dtype(_PLY_TYPES[p[0]]).itemsize
            polys.append(face or [])
        if name == "face":
            tris = _triangulate(polys)
        elif name == "tristrips":
            tris = _strips(polys)
    return verts, tris


def _strips(strips):
    """Triangle strips (-1 ends a strip) to triangles, every other one flipped; degenerate ones dropped."""
    tris = []
    for indices in strips:
        run = []
        for i in list(indices) + [-1]:
            if i < 0:
                for k in range(len(run) - 2):
                    t = (run[k], run[k + 1], run[k + 2]) if k % 2 == 0 else (run[k + 1], run[k], run[k + 2])
                    if len(set(t)) == 3:
                        tris.append(t)
                run = []
            else:
                run.append(i)
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def read_surface(path):
    ext = os.path.splitext(path)[1].lower()
    reader = {".obj": read_obj, ".off": read_off, ".stl": read_stl, ".ply": read_ply}.get(ext)
    if reader is None:
        raise ValueError("%s: unknown surface format %s (expected .obj .off .stl .ply)" % (path, ext))
    verts, tris = reader(path)
    if tris is None or verts is None:
        raise ValueError("%s: no vertices or faces" % path)
    return verts, tris


def write_off(path, verts, tris):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(tris)))
        np.savetxt(f, verts, fmt="%.17g")
        np.savetxt(f, np.hstack([np.full((len(tris), 1), 3), tris]), fmt="%d")


# ----------------------------------------------------------------------------------------------------------------
# The surface's defects (used to make the MANIFEST; cheap counts, no self-intersection test)

def surface_report(verts, tris):
    """Counts of the usual defects, after merging vertices at identical coordinates (as VTK's STL reader does)."""
    uniq, inverse = np.unique(verts, axis=0, return_inverse=True)
    t = inverse.reshape(-1)[tris]
    degenerate = (t[:, 0] == t[:, 1]) | (t[:, 1] == t[:, 2]) | (t[:, 0] == t[:, 2])
    e1, e2 = uniq[t[:, 1]] - uniq[t[:, 0]], uniq[t[:, 2]] - uniq[t[:, 0]]
    zero_area = (np.linalg.norm(np.cross(e1, e2), axis=1) == 0) & ~degenerate
    good = t[~degenerate]
    dup = len(good) - len(np.unique(np.sort(good, axis=1), axis=0))
    # Directed half-edges of the non-degenerate triangles.
    he = np.concatenate([good[:, [0, 1]], good[:, [1, 2]], good[:, [2, 0]]])
    und = np.sort(he, axis=1)
    keys, inv, counts = np.unique(und, axis=0, return_inverse=True, return_counts=True)
    inv = inv.reshape(-1)
    boundary = int(np.sum(counts == 1))
    nonmanifold = int(np.sum(counts > 2))
    # Orientation: a manifold edge whose two faces run it the same way.
    forward = (he[:, 0] < he[:, 1]).astype(np.int64)
    fsum = np.bincount(inv, weights=forward, minlength=len(keys))
    flipped = int(np.sum((counts == 2) & (fsum != 1)))
    # Components: faces joined across shared edges (union-find over the edge -> face map).
    nf = len(good)
    face_of_he = np.tile(np.arange(nf), 3)
    parent = np.arange(nf)

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    order = np.argsort(inv, kind="stable")
    sinv, sface = inv[order], face_of_he[order]
    same = np.nonzero(sinv[1:] == sinv[:-1])[0]
    for i in same:
        a, b = find(sface[i]), find(sface[i + 1])
        if a != b:
            parent[a] = b
    roots = np.array([find(i) for i in range(nf)]) if nf else np.zeros(0, int)
    components = len(np.unique(roots))
    lo, hi = uniq.min(axis=0), uniq.max(axis=0)
    return {"input_vertices": len(verts), "vertices": len(uniq), "triangles": len(tris),
            "degenerate": int(degenerate.sum()), "zero_area": int(zero_area.sum()), "duplicate": int(dup),
            "boundary_edges": boundary, "nonmanifold_edges": nonmanifold, "misoriented_edges": flipped,
            "components": components, "diagonal": float(np.linalg.norm(hi - lo))}


# ----------------------------------------------------------------------------------------------------------------
# Tet quality and fidelity

def read_medit(path):
    """Vertices and Tetrahedra of an ASCII Medit .mesh file."""
    it = _tokens(path)
    verts, tets = None, None
    for tok in it:
        if tok == "Vertices":
            n = int(next(it))
            verts = np.array([[float(next(it)) for _ in range(4)] for _ in range(n)]).reshape(-1, 4)[:, :3]
        elif tok == "Tetrahedra":
            n = int(next(it))
            tets = np.array([[int(next(it)) for _ in range(5)] for _ in range(n)], dtype=np.int64).reshape(-1, 5)
            tets = tets[:, :4] - 1
        elif tok == "End":
            break
    return verts, tets


def read_tetgen(stem):
    """TetGen's STEM.node and STEM.ele (element indices refer to the node numbers, which start at 0 or 1)."""
    node = np.loadtxt(stem + ".node", comments="#", skiprows=1, ndmin=2)
    ele = np.loadtxt(stem + ".ele", comments="#", skiprows=1, ndmin=2, dtype=np.int64)
    base = int(node[0, 0]) if len(node) else 0
    return node[:, 1:4], ele[:, 1:5] - base


def tet_quality(verts, tets):
    """Per tet: minimum and maximum dihedral angle (degrees) and the radius ratio 3r/R."""
    p = verts[tets]
    a, b, c, d = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    vol6 = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a)
    # Faces opposite each vertex and their outward normals (|n| = 2 area).
    faces = [(b, c, d, a), (a, d, c, b), (a, b, d, c), (a, c, b, d)]
    normals = []
    for x, y, z, opp in faces:
        n = np.cross(y - x, z - x)
        s = np.sign(np.einsum("ij,ij->i", n, x - opp))
        normals.append(n * s[:, None])
    normals = np.stack(normals, axis=1)
    areas2 = np.linalg.norm(normals, axis=2)
    unit = normals / np.maximum(areas2, 1e-300)[:, :, None]
    dihedral = []
    for i in range(4):
        for j in range(i + 1, 4):
            cosang = -np.einsum("ij,ij->i", unit[:, i], unit[:, j])
            dihedral.append(np.degrees(np.arccos(np.clip(cosang, -1.0, 1.0))))
    dihedral = np.stack(dihedral, axis=1)
    # Inradius r = 3V / S; circumradius from the edge products (Crelle's formula).
    vol = np.abs(vol6) / 6.0
    r = 3.0 * vol / np.maximum(areas2.sum(axis=1) / 2.0, 1e-300)
    l2 = lambda u, v: np.linalg.norm(u - v, axis=1)
    pa, pb, pc = l2(a, b) * l2(c, d), l2(a, c) * l2(b, d), l2(a, d) * l2(b, c)
    prod = (pa + pb + pc) * (pa + pb - pc) * (pa - pb + pc) * (-pa + pb + pc)
    big_r = np.sqrt(np.maximum(prod, 0.0)) / np.maximum(24.0 * vol, 1e-300)
    ratio = np.where(big_r > 0, 3.0 * r / np.maximum(big_r, 1e-300), 0.0)
    return dihedral.min(axis=1), dihedral.max(axis=1), ratio, vol6


def boundary_faces(tets, verts):
    """Faces of exactly one tet, oriented outward."""
    f = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 3, 2]], tets[:, [0, 1, 3]], tets[:, [0, 2, 1]]])
    opp = np.concatenate([tets[:, 0], tets[:, 1], tets[:, 2], tets[:, 3]])
    _, idx, counts = np.unique(np.sort(f, axis=1), axis=0, return_index=True, return_counts=True)
    keep = idx[counts == 1]
    f, opp = f[keep], opp[keep]
    x, y, z = verts[f[:, 0]], verts[f[:, 1]], verts[f[:, 2]]
    wrong = np.einsum("ij,ij->i", np.cross(y - x, z - x), x - verts[opp]) < 0
    f[wrong] = f[wrong][:, [0, 2, 1]]
    return f


def point_triangle_distance(p, a, b, c):
    """Distances from points p to triangles (a, b, c), row by row (Ericson, Real-Time Collision Detection 5.1.5)."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = np.einsum("ij,ij->i", ab, ap), np.einsum("ij,ij->i", ac, ap)
    bp = p - b
    d3, d4 = np.einsum("ij,ij->i", ab, bp), np.einsum("ij,ij->i", ac, bp)
    cp = p - c
    d5, d6 = np.einsum("ij,ij->i", ab, cp), np.einsum("ij,ij->i", ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    q = np.empty_like(p)
    done = np.zeros(len(p), dtype=bool)

    def put(mask, value):
        m = mask & ~done
        q[m] = value[m] if value.ndim == 2 else value
        done[m] = True
    with np.errstate(divide="ignore", invalid="ignore"):
        put((d1 <= 0) & (d2 <= 0), a)
        put((d3 >= 0) & (d4 <= d3), b)
        put((d6 >= 0) & (d5 <= d6), c)
        v = d1 / (d1 - d3)
        put((vc <= 0) & (d1 >= 0) & (d3 <= 0), a + v[:, None] * ab)
        w = d2 / (d2 - d6)
        put((vb <= 0) & (d2 >= 0) & (d6 <= 0), a + w[:, None] * ac)
        w2 = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        put((va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0), b + w2[:, None] * (c - b))
        denom = 1.0 / (va + vb + vc)
        v, w = vb * denom, vc * denom
        put(np.ones(len(p), dtype=bool), a + v[:, None] * ab + w[:, None] * ac)
    bad = ~np.isfinite(q).all(axis=1)  # degenerate triangle: its nearest vertex
    if bad.any():
        q[bad] = a[bad]
        for v3 in (b, c):
            closer = bad & (np.linalg.norm(p - v3, axis=1) < np.linalg.norm(p - q, axis=1))
            q[closer] = v3[closer]
    return np.linalg.norm(p - q, axis=1)


def distance_to_surface(points, verts, faces, k_faces=16, k_verts=4, chunk=20000):
    """Upper bound of the distance from each point to the triangles (see the module docstring)."""
    centroids = verts[faces].mean(axis=1)
    ctree = cKDTree(centroids)
    used = np.unique(faces)
    vtree = cKDTree(verts[used])
    # Triangles around each boundary vertex (CSR).
    order = np.argsort(faces.reshape(-1), kind="stable")
    vid = faces.reshape(-1)[order]
    start = np.searchsorted(vid, used)
    stop = np.searchsorted(vid, used, side="right")
    tri_of = order // 3
    out = np.empty(len(points))
    kf, kv = min(k_faces, len(faces)), min(k_verts, len(used))
    for s in range(0, len(points), chunk):
        p = points[s:s + chunk]
        _, cand = ctree.query(p, k=kf)
        cand = cand.reshape(len(p), -1)
        best = np.full(len(p), np.inf)
        for j in range(cand.shape[1]):
            t = faces[cand[:, j]]
            best = np.minimum(best, point_triangle_distance(p, verts[t[:, 0]], verts[t[:, 1]], verts[t[:, 2]]))
        _, near = vtree.query(p, k=kv)
        near = near.reshape(len(p), -1)
        for j in range(near.shape[1]):
            lo, hi = start[near[:, j]], stop[near[:, j]]
            span = int((hi - lo).max())
            for k in range(span):
                ok = lo + k < hi
                idx = np.where(ok, lo + k, lo)
                t = faces[tri_of[idx]]
                d = point_triangle_distance(p, verts[t[:, 0]], verts[t[:, 1]], verts[t[:, 2]])
                best = np.where(ok, np.minimum(best, d), best)
        out[s:s + chunk] = best
    return out


def inside_tets(points, verts, tets, k=32, chunk=5000):
    """True where a point lies in one of the k tets with the nearest centroids (barycentric test)."""
    tree = cKDTree(verts[tets].mean(axis=1))
    k = min(k, len(tets))
    inside = np.zeros(len(points), dtype=bool)
    for s in range(0, len(points), chunk):
        p = points[s:s + chunk]
        _, cand = tree.query(p, k=k)
        cand = cand.reshape(len(p), -1)
        for j in range(cand.shape[1]):
            q = verts[tets[cand[:, j]]]
            m = np.stack([q[:, 1] - q[:, 0], q[:, 2] - q[:, 0], q[:, 3] - q[:, 0]], axis=2)
            ok = np.abs(np.linalg.det(m)) > 0
            lam = np.zeros((len(p), 3))
            lam[ok] = np.linalg.solve(m[ok], (p - q[:, 0])[ok][:, :, None])[:, :, 0]
            eps = -1e-9
            inside[s:s + chunk] |= ok & (lam >= eps).all(axis=1) & (lam.sum(axis=1) <= 1 - eps)
    return inside


def measure(verts, tets, input_points, diagonal):
    """The figures of one tet mesh (see the module docstring)."""
    tets = np.asarray(tets, dtype=np.int64)
    used = np.unique(tets)
    dmin, dmax, ratio, vol6 = tet_quality(verts, tets)
    faces = boundary_faces(tets, verts)
    on_boundary = np.zeros(len(verts), dtype=bool)
    on_boundary[faces.reshape(-1)] = True
    free = ~on_boundary[tets].all(axis=1)
    row = {
        "vertices": int(len(used)), "tets": int(len(tets)),
        # Tools order their tets either way: inverted means against the mesh's majority orientation, or flat.
        "inverted": int(np.sum(vol6 * (1.0 if vol6.sum() >= 0 else -1.0) <= 0)),
        "min_dihedral": float(dmin.min()), "max_dihedral": float(dmax.max()),
        "mean_radius_ratio": float(ratio.mean()),
        "below10": int(np.sum(dmin < 10.0)),
        "free_below15": int(np.sum(free & (dmin < FREE_SLIVER_DEGREES))),
        "locked_below15": int(np.sum(~free & (dmin < FREE_SLIVER_DEGREES))),
        "boundary_faces": int(len(faces)),
    }
    if cKDTree is not None and len(faces):
        d = distance_to_surface(input_points, verts, faces) / diagonal
        row["dist_max"], row["dist_p99"] = float(d.max()), float(np.percentile(d, 99))
        far = d > 1e-4  # points closer than this are on the boundary either way
        lost = d.copy()
        if far.any():
            inside = inside_tets(input_points[far], verts, tets)
            sub = lost[far]
            sub[inside] = 0.0
            lost[far] = sub
            row["inner_points"] = int(inside.sum())
        else:
            row["inner_points"] = 0
        row["lost_max"], row["lost_p99"] = float(lost.max()), float(np.percentile(lost, 99))
    return row


# ----------------------------------------------------------------------------------------------------------------
# Running the tools

def run_bounded(cmd, timeout, wall_factor, cwd=None, env=None):
    """Runs cmd (odt_bounded_run.run_bounded: timeout in CPU seconds of the process itself, the wall clock capped
    at wall_factor times it, output and errors in one text); returns (status, wall seconds, CPU seconds, peak RSS
    MiB, output), status None = timed out."""
    r = odt_bounded_run.run_bounded(cmd, timeout, wall_factor * timeout, cwd=cwd, env=env, merge_output=True,
                                    children=False)
    return r.returncode, r.seconds, r.cpu_seconds, r.peak_mib, r.stdout


def last_message(text, words=("error", "Error", "ERROR", "refus", "fail", "Fail", "intersect", "Jump", "abort")):
    lines = [" ".join(l.split()) for l in text.splitlines() if l.strip()]
    hits = [l for l in lines if any(w in l for w in words)]
    pick = hits[-1] if hits else (lines[-1] if lines else "")
    return pick[:160]


def tetgen_message(text):
    """TetGen's refusal: Debian's build aborts on an uncaught int after the stage it was in, often silently."""
    lines = [" ".join(l.split()) for l in text.splitlines() if l.strip()]
    if any(l.startswith("terminate called") for l in lines):
        stages = [l for l in lines if l.endswith("...") or l.startswith("Error") or "intersect" in l]
        return "aborted (uncaught exception) after: " + (stages[-1] if stages else "start")[:120]
    return last_message(text)


def odtmesh_supports_repair(odtmesh):
    try:
        out = subprocess.run([odtmesh, "--help"], capture_output=True, text=True, timeout=30)
        return "--surface-repair" in out.stdout + out.stderr
    except (OSError, subprocess.TimeoutExpired):
        return False


def run_odtmesh(args, model, work, extra):
    out = os.path.join(work, "out.mesh")
    status, seconds, cpu, mem, text = run_bounded([args.odtmesh, model, "-o", out] + extra, args.timeout,
                                                  args.wall_factor)
    row = {"status": status, "seconds": seconds, "cpu_seconds": cpu, "peak_mib": mem}
    if status == 0 and os.path.exists(out):
        verts, tets = read_medit(out)
        return row, verts, tets, text
    row["error"] = "timeout" if status is None else last_message(text)
    return row, None, None, text


def run_tetgen(args, verts, tris, work):
    off = os.path.join(work, "in.off")
    write_off(off, verts, tris)
    # Line-buffered through stdbuf: an abort would otherwise lose TetGen's buffered messages.
    prefix = ["stdbuf", "-oL"] if shutil.which("stdbuf") else []
    status, seconds, cpu, mem, text = run_bounded(
        prefix + [args.tetgen, "-" + args.tetgen_switches.lstrip("-"), off], args.timeout, args.wall_factor, cwd=work)
    row = {"status": status, "seconds": seconds, "cpu_seconds": cpu, "peak_mib": mem}
    stem = os.path.join(work, "in.1")
    if status == 0 and os.path.exists(stem + ".ele"):
        v, t = read_tetgen(stem)
        return row, v, t, text
    if status == 0:
        row["error"] = "exit 0 but no tets (%s)" % last_message(text, ("Mesh tetrahedra",))
    else:
        row["error"] = "timeout" if status is None else tetgen_message(text)
    return row, None, None, text


def run_ftetwild(args, verts, tris, work):
    src = os.path.join(work, "in.npz")
    out = os.path.join(work, "out.npz")
    np.savez(src, verts=verts, tris=tris)
    status, seconds, cpu, mem, text = run_bounded(
        [args.ftetwild_python, os.path.abspath(__file__), "--ftetwild-child", src, out], args.timeout,
        args.wall_factor)
    row = {"status": status, "seconds": seconds, "cpu_seconds": cpu, "peak_mib": mem}
    if status == 0 and os.path.exists(out):
        z = np.load(out)
        return row, z["verts"], z["tets"], text
    row["error"] = "timeout" if status is None else last_message(text)
    return row, None, None, text


def ftetwild_child(src, out):
    """Runs in the venv's Python: fTetWild at pytetwild's defaults, one thread."""
    import importlib.machinery
    import importlib.util
    import site
    so = None
    for d in site.getsitepackages() + [site.getusersitepackages()]:
        hits = glob.glob(os.path.join(d, "pytetwild", "PyfTetWildWrapper*.so"))
        if hits:
            so = hits[0]
            break
    if so is None:
        print("error: pytetwild is not installed in %s" % sys.executable)
        return 3
    name = "pytetwild.PyfTetWildWrapper"
    loader = importlib.machinery.ExtensionFileLoader(name, so)
    module = importlib.util.module_from_spec(importlib.util.spec_from_file_location(name, so, loader=loader))
    loader.exec_module(module)
    z = np.load(src)
    verts = np.ascontiguousarray(z["verts"], dtype=np.float64)
    tris = np.ascontiguousarray(z["tris"], dtype=np.uint32)
    # pytetwild.tetrahedralize's defaults: optimize, simplify, edge length diagonal/20, envelope 1e-3,
    # stop energy 10, 80 optimisation iterations; here one thread (the machine is shared).
    v, t = module.tetrahedralize_mesh(verts, tris, True, False, 0.05, 0.0, 1e-3, 10.0, False, 1, 80, 6, True, False,
                                      False, np.zeros((0, 3)), np.zeros((0, 4), np.int32), np.zeros(0))
    if len(t) == 0:
        print("error: fTetWild returned no tets")
        return 4
    np.savez(out, verts=np.asarray(v, dtype=np.float64), tets=np.asarray(t, dtype=np.int64))
    return 0


# ----------------------------------------------------------------------------------------------------------------

def read_manifest(path):
    base = os.path.dirname(os.path.abspath(path))
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader((l for l in f if not l.startswith("#")), delimiter="\t")]
    for r in rows:
        if not os.path.isabs(r["file"]):
            r["file"] = os.path.join(base, r["file"])
    return rows


COLUMNS = ["model", "tool", "meshable", "ok", "seconds", "cpu_seconds", "peak_mib", "vertices", "tets", "inverted", "min_dihedral",
           "max_dihedral", "mean_radius_ratio", "below10", "free_below15", "locked_below15", "dist_max", "dist_p99",
           "lost_max", "lost_p99", "inner_points", "error"]


def fmt(row, key, spec):
    v = row.get(key)
    return "–" if v is None or v == "" else spec % v


def table(rows, tools, header):
    lines = [header, "",
             "| model | tool | result | time (s) | CPU (s) | peak MiB | vertices | tets | min∠ | max∠ | mean 3r/R | < 10° | "
             "free < 15° | dist max / p99 (all) | lost max / p99 |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        if r["ok"]:
            result = "ok" if not r.get("inverted") else "ok, %d inverted" % r["inverted"]
        else:
            result = "**failed**: " + str(r.get("error", "")).replace("|", "/")
        dist = "%s / %s" % (fmt(r, "dist_max", "%.2e"), fmt(r, "dist_p99", "%.2e"))
        lost = "%s / %s" % (fmt(r, "lost_max", "%.2e"), fmt(r, "lost_p99", "%.2e"))
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["model"], r["tool"], result, fmt(r, "seconds", "%.1f"), fmt(r, "cpu_seconds", "%.1f"),
            fmt(r, "peak_mib", "%.0f"),
            fmt(r, "vertices", "%d"), fmt(r, "tets", "%d"), fmt(r, "min_dihedral", "%.2f°"),
            fmt(r, "max_dihedral", "%.2f°"), fmt(r, "mean_radius_ratio", "%.3f"), fmt(r, "below10", "%d"),
            fmt(r, "free_below15", "%d"), dist if r["ok"] else "–", lost if r["ok"] else "–"))
    lines.append("")
    models = sorted({r["model"] for r in rows})
    lines.append("| tool | meshed | meshed of the meshable | free tets < 15° on | median CPU (s) of the meshed | "
                 "median mean 3r/R | median lost p99 |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|")
    for tool in tools:
        rs = [r for r in rows if r["tool"] == tool]
        if not rs:
            continue
        ok = [r for r in rs if r["ok"]]
        med = lambda key: ("%.3g" % float(np.median([r[key] for r in ok if r.get(key) is not None]))
                           if ok and any(r.get(key) is not None for r in ok) else "–")
        meshable = [r for r in rs if r.get("meshable") != "no"]
        lines.append("| %s | %d of %d | %d of %d | %d | %s | %s | %s |" % (
            tool, len(ok), len(rs), sum(1 for r in meshable if r["ok"]), len(meshable),
            sum(1 for r in ok if r.get("free_below15")), med("cpu_seconds"),
            med("mean_radius_ratio"), med("lost_p99")))
    lines.append("")
    lines.append("%d models (%d meshable: the others are a 2D sheet, an open face scan or a random soup, which "
                 "enclose no volume)." % (len(models), len({r["model"] for r in rows if r.get("meshable") != "no"})))
    return "\n".join(lines)


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--corpus", help="MANIFEST.tsv of the corpus")
    p.add_argument("--odtmesh", default="", help="the odtmesh binary")
    p.add_argument("--tetgen", default=shutil.which("tetgen") or "/usr/bin/tetgen")
    p.add_argument("--tetgen-switches", default="pq1.2", help="TetGen's switches (default pq1.2)")
    p.add_argument("--ftetwild-python", default="", help="a Python with pytetwild (a venv's bin/python)")
    p.add_argument("--tools", default="odtmesh,odtmesh-repair,tetgen,ftetwild")
    p.add_argument("--timeout", type=float, default=120.0,
                   help="CPU seconds per tool and model (default 120); the wall clock is capped at --wall-factor "
                        "times this")
    p.add_argument("--wall-factor", type=float, default=4.0, help="wall-clock cap as a multiple of --timeout")
    p.add_argument("--jobs", type=int, default=1, help="only 1: one tool at a time (the timings stay comparable)")
    p.add_argument("--only", default="", help="comma-separated model names")
    p.add_argument("--out", default="", help="write the Markdown table here (also printed)")
    p.add_argument("--csv", default="", help="write the rows as CSV here")
    p.add_argument("--label", default="", help="a line naming the binary and commit, put above the table")
    p.add_argument("--keep", default="", help="keep each run's output files under this folder")
    p.add_argument("--merge", default="", help="print one table from these comma-separated CSVs of earlier runs "
                   "(rows in the order given) instead of running")
    p.add_argument("--ftetwild-child", nargs=2, metavar=("IN.npz", "OUT.npz"), help=argparse.SUPPRESS)
    return p.parse_args()


def main():
    args = parse_args()
    if args.ftetwild_child:
        return ftetwild_child(*args.ftetwild_child)
    if args.merge:
        rows = []
        for path in args.merge.split(","):
            rows += read_csv(path)
        if args.corpus:  # the MANIFEST's meshable column, for CSVs written before it was recorded
            meshable = {m["name"]: m.get("meshable", "") for m in read_manifest(args.corpus)}
            for r in rows:
                r["meshable"] = r.get("meshable") or meshable.get(r["model"], "")
        tools = list(dict.fromkeys(r["tool"] for r in rows))
        order = list(dict.fromkeys(r["model"] for r in rows))
        rows.sort(key=lambda r: (order.index(r["model"]), tools.index(r["tool"])))
        text = table(rows, tools, args.label or "wild corpus (merged: %s)" % args.merge)
        print(text)
        if args.out:
            with open(args.out, "w") as f:
                f.write(text + "\n")
        return 0
    if not args.corpus:
        print("wild_corpus.py: --corpus MANIFEST.tsv is required", file=sys.stderr)
        return 2
    if args.jobs != 1:
        print("wild_corpus.py: only --jobs 1 is supported (one run at a time keeps timings comparable)",
              file=sys.stderr)
        return 2
    if cKDTree is None:
        print("wild_corpus.py: scipy is missing: distances are not measured", file=sys.stderr)
    tools = [t.strip() for t in args.tools.split(",") if t.strip()]
    if "odtmesh-repair" in tools and not (args.odtmesh and odtmesh_supports_repair(args.odtmesh)):
        print("(odtmesh-repair skipped: %s has no --surface-repair)" % (args.odtmesh or "no odtmesh"),
              file=sys.stderr)
        tools.remove("odtmesh-repair")
    if "ftetwild" in tools and not args.ftetwild_python:
        print("(ftetwild skipped: no --ftetwild-python)", file=sys.stderr)
        tools.remove("ftetwild")
    if "odtmesh" in tools and not args.odtmesh:
        tools.remove("odtmesh")
    models = read_manifest(args.corpus)
    if args.only:
        wanted = {w.strip() for w in args.only.split(",") if w.strip()}
        models = [m for m in models if m["name"] in wanted]
    rows = []
    total = time.perf_counter()
    for m in models:
        verts, tris = read_surface(m["file"])
        lo, hi = verts[np.unique(tris)].min(axis=0), verts[np.unique(tris)].max(axis=0)
        diagonal = float(np.linalg.norm(hi - lo))
        points = np.unique(verts[np.unique(tris)], axis=0)
        for tool in tools:
            work = tempfile.mkdtemp(prefix="wild_")
            print("%s: %s" % (m["name"], tool), file=sys.stderr, flush=True)
            try:
                if tool == "odtmesh":
                    row, v, t, text = run_odtmesh(args, m["file"], work, [])
                elif tool == "odtmesh-repair":
                    row, v, t, text = run_odtmesh(args, m["file"], work, ["--surface-repair", "auto"])
                elif tool == "tetgen":
                    row, v, t, text = run_tetgen(args, verts, tris, work)
                elif tool == "ftetwild":
                    row, v, t, text = run_ftetwild(args, verts, tris, work)
                else:
                    raise ValueError("unknown tool " + tool)
                row.update({"model": m["name"], "tool": tool, "meshable": m.get("meshable", "")})
                row["ok"] = v is not None and t is not None and len(t) > 0
                if v is not None and t is not None and len(t) == 0:
                    row["error"] = "no tets"
                if row["ok"]:
                    row.update(measure(v, t, points, diagonal))
                if args.keep:
                    dest = os.path.join(args.keep, m["name"], tool)
                    os.makedirs(dest, exist_ok=True)
                    with open(os.path.join(dest, "log.txt"), "w") as f:
                        f.write(text)
                    for g in glob.glob(os.path.join(work, "out.*")) + glob.glob(os.path.join(work, "in.1.*")):
                        shutil.copy(g, dest)
            finally:
                shutil.rmtree(work, ignore_errors=True)
            print("  %s %.1f s%s" % ("ok" if row["ok"] else "FAILED", row["seconds"],
                                     "" if row["ok"] else ": " + row.get("error", "")), file=sys.stderr, flush=True)
            rows.append(row)
            if args.csv:
                write_csv(args.csv, rows)
    header = args.label or "wild corpus"
    text = table(rows, tools, header) + ("\nTotal %.0f s, timeout %.0f CPU s per run (wall cap %.0f s), one run at "
                                         "a time.\n") % (time.perf_counter() - total, args.timeout,
                                                          args.timeout * args.wall_factor)
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    if args.csv:
        write_csv(args.csv, rows)
    return 0


def read_csv(path):
    """Rows of an earlier run's CSV, with numbers back as numbers."""
    out = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            row = {}
            for k, v in r.items():
                if v == "" or k in ("model", "tool", "meshable", "error"):
                    row[k] = v if v != "" or k in ("model", "tool", "meshable") else None
                elif k == "ok":
                    row[k] = v == "True"
                else:
                    row[k] = float(v) if any(c in v for c in ".en") else int(v)
            if row.get("error") is None:
                row.pop("error", None)
            out.append(row)
    return out


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in COLUMNS})


if __name__ == "__main__":
    sys.exit(main())

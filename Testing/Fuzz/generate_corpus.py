#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the fuzz corpus: nasty surfaces and density grids for odtmesh.

    /usr/bin/python3 Testing/Fuzz/generate_corpus.py --data Data --out DIR [--seed S]

Writes the files into DIR and DIR/manifest.json, one entry per case:
{"name", "file", "args" (extra odtmesh arguments), "expect" ("valid": exit 0
with a valid mesh; "error": a clean error; "any": either), "message" (a
substring the error must contain, optional)}. Deterministic for a seed.

The cases (issue 17 and issue 12 item 2):
  - named: Schönhardt prisms (both twists), a UV sphere with pole fans
    (vtkSphereSource 48 x 32, scaled and rotated), a 12-triangle slab
    1 x 1 x 0.02 and 1 x 1 x 0.001, a box stretched 1e6 and 1e9 times, a
    unit cube 1e15 and 1e8 from the origin, a density scaled by 1e200 and
    1e-200, a surface with unused and duplicated points, out-of-range and
    negative point ids in .vtp, .vtk, .obj and .ply (ASCII and binary),
    --points 100000000 and a tiny --max-memory (refused by the memory
    estimate), the sizing field of a thin slab;
  - random: from three base surfaces in every format (.vtp, .stl ASCII and
    binary, .obj, .ply ASCII and binary, legacy .vtk), random index
    corruption, random coordinate noise at three scales, truncated files
    and bit-flipped files.
Needs Debian's /usr/bin/python3 (vtkmodules from python3-paraview, numpy).
"""
import argparse
import json
import math
import os
import random
import struct

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataReader, vtkXMLPolyDataWriter

# Small runs: the corpus checks robustness, not quality.
FAST = ["--points", "40", "--optimizer", "lbfgs", "--max-iterations", "8"]


# ------------------------------------------------------------ shapes
def read_vtp(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return from_polydata(r.GetOutput())


def from_polydata(poly):
    """Points and triangles (polygons triangulated) as numpy arrays."""
    t = vtkTriangleFilter()
    t.SetInputData(poly)
    t.Update()
    out = t.GetOutput()
    pts = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    tris = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    return pts, tris


def box(sx=1.0, sy=1.0, sz=1.0):
    """An axis-aligned box of 12 triangles, outward."""
    pts = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], dtype=np.float64)
    pts = (pts - 0.5) * np.array([sx, sy, sz])
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    return pts, np.array(tris, dtype=np.int64)


def schonhardt(twist_degrees):
    """A triangular prism whose top is twisted, each side split along its
    reflex diagonal: valid, but no tetrahedralisation without interior points."""
    tw = math.radians(twist_degrees)
    bottom = [(math.cos(2 * math.pi * k / 3), math.sin(2 * math.pi * k / 3), 0.0) for k in range(3)]
    top = [(math.cos(2 * math.pi * k / 3 + tw), math.sin(2 * math.pi * k / 3 + tw), 1.0) for k in range(3)]
    tris = [(0, 2, 1), (3, 4, 5)]
    for k in range(3):
        a, b = k, (k + 1) % 3
        if twist_degrees > 0:
            tris += [(a, b, 3 + b), (a, 3 + b, 3 + a)]
        else:
            tris += [(a, b, 3 + a), (b, 3 + b, 3 + a)]
    return np.array(bottom + top, dtype=np.float64), np.array(tris, dtype=np.int64)


def uv_sphere():
    s = vtkSphereSource()
    s.SetThetaResolution(48)
    s.SetPhiResolution(32)
    t = vtkTransform()
    t.RotateZ(20)
    t.RotateX(30)
    t.Scale(3.0, 1.5, 1.0)
    f = vtkTransformPolyDataFilter()
    f.SetInputConnection(s.GetOutputPort())
    f.SetTransform(t)
    f.Update()
    return from_polydata(f.GetOutput())


# ------------------------------------------------------------ writers
def polydata(pts, tris):
    poly = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(pts, dtype=np.float64), deep=True))
    poly.SetPoints(points)
    cells = vtkCellArray()
    for t in tris:
        cells.InsertNextCell(len(t), [int(i) for i in t])
    poly.SetPolys(cells)
    return poly


def write_vtp(pts, tris, path, compressed=True):
    w = vtkXMLPolyDataWriter()
    w.SetInputData(polydata(pts, tris))
    w.SetFileName(path)
    w.SetDataModeToBinary()  # inline binary: Debian 12's expat breaks appended
    if not compressed:
        w.SetCompressorTypeToNone()
    assert w.Write() == 1, path


def write_vtk(pts, tris, path, binary=False):
    w = vtkPolyDataWriter()
    w.SetInputData(polydata(pts, tris))
    w.SetFileName(path)
    if binary:
        w.SetFileTypeToBinary()
    assert w.Write() == 1, path


def write_obj(pts, tris, path, one_based=True):
    with open(path, "w") as f:
        for p in pts:
            f.write("v %.17g %.17g %.17g\n" % tuple(p))
        for t in tris:
            f.write("f %s\n" % " ".join(str(int(i) + (1 if one_based and i >= 0 else 0)) for i in t))


def write_off(pts, tris, path):
    with open(path, "w") as f:
        f.write("OFF\n# fuzz corpus\n%d %d 0\n" % (len(pts), len(tris)))
        for p in pts:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in tris:
            f.write("%d %s\n" % (len(t), " ".join(str(int(i)) for i in t)))


def write_ply(pts, tris, path, binary=False, big_endian=False):
    header = ("ply\nformat %s 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
              "property double z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n") % (
        ("binary_big_endian" if big_endian else "binary_little_endian") if binary else "ascii", len(pts), len(tris))
    with open(path, "wb") as f:
        f.write(header.encode())
        if binary:
            e = ">" if big_endian else "<"
            for p in pts:
                f.write(struct.pack(e + "ddd", *p))
            for t in tris:
                f.write(struct.pack(e + "B", len(t)) + struct.pack(e + "%di" % len(t), *[int(i) for i in t]))
        else:
            for p in pts:
                f.write(("%.17g %.17g %.17g\n" % tuple(p)).encode())
            for t in tris:
                f.write(("%d %s\n" % (len(t), " ".join(str(int(i)) for i in t))).encode())


def write_stl(pts, tris, path, binary=True):
    tri_pts = pts[tris]
    normals = np.cross(tri_pts[:, 1] - tri_pts[:, 0], tri_pts[:, 2] - tri_pts[:, 0])
    if binary:
        with open(path, "wb") as f:
            f.write(b"odt fuzz corpus".ljust(80, b" "))
            f.write(struct.pack("<I", len(tris)))
            for n, t in zip(normals, tri_pts):
                f.write(struct.pack("<12fH", *n, *t[0], *t[1], *t[2], 0))
    else:
        with open(path, "w") as f:
            f.write("solid odt\n")
            for n, t in zip(normals, tri_pts):
                f.write("facet normal %.9g %.9g %.9g\n outer loop\n" % tuple(n))
                for p in t:
                    f.write("  vertex %.17g %.17g %.17g\n" % tuple(p))
                f.write(" endloop\nendfacet\n")
            f.write("endsolid odt\n")


def write_vti(path, lo, hi, n, function, name="Density"):
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetOrigin(lo, lo, lo)
    h = (hi - lo) / (n - 1)
    image.SetSpacing(h, h, h)
    values = vtkDoubleArray()
    values.SetName(name)
    values.SetNumberOfTuples(n ** 3)
    i = 0
    for k in range(n):
        for j in range(n):
            for m in range(n):
                values.SetValue(i, function(lo + m * h, lo + j * h, lo + k * h))
                i += 1
    image.GetPointData().SetScalars(values)
    w = vtkXMLImageDataWriter()
    w.SetInputData(image)
    w.SetFileName(path)
    w.SetDataModeToBinary()
    assert w.Write() == 1, path


WRITERS = {
    "vtp": lambda p, t, f: write_vtp(p, t, f),
    "stl": lambda p, t, f: write_stl(p, t, f, binary=True),
    "stl-ascii": lambda p, t, f: write_stl(p, t, f, binary=False),
    "obj": write_obj,
    "ply": lambda p, t, f: write_ply(p, t, f, binary=True),
    "ply-ascii": lambda p, t, f: write_ply(p, t, f, binary=False),
    "ply-be": lambda p, t, f: write_ply(p, t, f, binary=True, big_endian=True),
    "vtk": lambda p, t, f: write_vtk(p, t, f),
    "vtk-binary": lambda p, t, f: write_vtk(p, t, f, binary=True),
    "off": write_off,
}
EXTENSION = {k: k.split("-")[0] for k in WRITERS}


# ------------------------------------------------------------ the corpus
class Corpus:
    def __init__(self, out):
        self.out = out
        self.cases = []

    def path(self, name, ext):
        return os.path.join(self.out, "%s.%s" % (name, ext))

    def add(self, name, path, args=(), expect="any", message=""):
        self.cases.append({"name": name, "file": os.path.basename(path), "args": list(args),
                           "expect": expect, "message": message})

    def shape(self, name, pts, tris, fmt="vtp", args=FAST, expect="valid", message=""):
        path = self.path(name, EXTENSION[fmt])
        WRITERS[fmt](pts, tris, path)
        self.add(name, path, args, expect, message)
        return path


def named_cases(c, data):
    cube_pts, cube_tris = read_vtp(os.path.join(data, "cube_coarse.vtp"))
    # Issue 17 item 1: TetGen crashed (SIGSEGV) or looped on these.
    c.shape("schonhardt_plus", *schonhardt(25.0), args=["--points", "60"])
    c.shape("schonhardt_minus", *schonhardt(-25.0), args=["--points", "60"])
    c.shape("schonhardt_minus_2000", *schonhardt(-25.0),
            args=["--points", "2000", "--optimizer", "lbfgs", "--max-iterations", "3", "--no-sliver-perturbation"])
    # Issue 12 item 2: pole fans of thin triangles.
    c.shape("uv_sphere", *uv_sphere(), args=["--points", "300", "--optimizer", "lbfgs", "--max-iterations", "10"])
    c.shape("uv_sphere_seed3", *uv_sphere(),
            args=["--points", "1000", "--seed", "3", "--optimizer", "lbfgs", "--max-iterations", "5"])
    # Item 3: thin shapes (the sampler looped forever).
    c.shape("slab_0.02", *box(1, 1, 0.02), args=["--points", "30", "--optimizer", "lbfgs", "--max-iterations", "5"])
    c.shape("slab_0.001", *box(1, 1, 0.001), args=["--points", "30", "--optimizer", "lbfgs", "--max-iterations", "5"])
    c.shape("slab_0.02_points1", *box(1, 1, 0.02), args=["--points", "1"])
    c.shape("stretched_1e6", *box(1e6, 1, 1), args=["--points", "30", "--optimizer", "lbfgs", "--max-iterations", "5"])
    # 1e9 : 1 : 1: its end caps are below the precision of the normalised
    # coordinates (zero-area triangles), so SurfaceRepair Auto wraps it, at
    # the default offset (1e-3 of the diagonal, a million times its
    # thickness); both a refusal and that wrapped solid are right answers.
    c.shape("stretched_1e9", *box(1e9, 1, 1), args=FAST, expect="any")
    # The default mode (boundary remeshed) on the same hostile shapes.
    for name, shape in (("uv_sphere", uv_sphere()), ("schonhardt_plus", schonhardt(25.0)),
                        ("slab_0.02", box(1, 1, 0.02)), ("stretched_1e6", box(1e6, 1, 1))):
        c.shape(name + "_remeshed", *shape, args=FAST + ["--remesh-boundary"], expect="any")
    # Item 4: coordinates far from the origin.
    c.shape("cube_at_1e15", cube_pts + 1e15, cube_tris, expect="error", message="precision")
    c.shape("cube_at_1e8", cube_pts + 1e8, cube_tris, expect="valid")
    # Item 5: a density scaled by 1e+-200 (normalised by its maximum).
    for scale, label in ((1e200, "1e200"), (1e-200, "1e-200")):
        grid = os.path.join(c.out, "density_%s.vti" % label)
        write_vti(grid, -1.2, 1.2, 9, lambda x, y, z, s=scale: s * math.exp(x))
        path = c.path("cube_density_%s" % label, "vtp")
        write_vtp(cube_pts, cube_tris, path)
        c.add("cube_density_%s" % label, path, FAST + ["--density", grid], "valid")
    # Item 8: memory.
    path = c.path("cube_points_1e8", "vtp")
    write_vtp(cube_pts, cube_tris, path)
    c.add("cube_points_1e8", path, ["--points", "100000000"], "error", "memory")
    c.add("cube_max_memory_1", path, FAST + ["--max-memory", "1"], "error", "MaximumMemory")
    # (a 24³ grid: its smallest spacing asks for about 260,000 samples, the
    # automatic spacing widens to 2 per node, 27,648; the default 64³ grid
    # behaves the same at 524,288 samples, about 30 s)
    c.shape("slab_sizing_field", *box(1, 1, 0.02), args=["--auto-density", "--sizing-dimensions", "24", "--points",
                                                         "30", "--optimizer", "lbfgs", "--max-iterations", "3"])
    # Item 9: unused and duplicated points (InputPointId maps back).
    pts = np.vstack([cube_pts, [[5.0, 5.0, 5.0], [-7.0, 0.0, 1.0]], cube_pts[:3]])
    tris = cube_tris.copy()
    tris[0] = [len(cube_pts) + 2, tris[0][1], tris[0][2]]  # a duplicate of point 0 used instead of it
    c.shape("cube_unused_and_duplicate_points", pts, tris)
    # Item 2: point ids out of range and negative, in every format with ids.
    n = len(cube_pts)
    for fmt in ("vtp", "vtk", "obj", "ply", "ply-ascii", "vtk-binary", "off"):
        for label, bad in (("out_of_range", n + 7), ("negative", -5 if fmt != "obj" else -(n + 50))):
            tris = cube_tris.copy()
            tris[3][1] = bad
            c.shape("bad_id_%s_%s" % (label, fmt), cube_pts, tris, fmt, expect="error")


def broken_cases(c, data, rng):
    """Issue 26: broken surfaces that SurfaceRepair Auto (the default) now
    meshes: holes, a soup with cracks, intersecting shells, a non-manifold
    vertex; an open sheet is still refused ("no volume")."""
    sphere_pts, sphere_tris = read_vtp(os.path.join(data, "sphere.vtp"))
    centroids = sphere_pts[sphere_tris].mean(axis=1)
    top = centroids[:, 2] > np.percentile(centroids[:, 2], 90)
    c.shape("broken_holes", sphere_pts, sphere_tris[~top], expect="valid")
    one = np.ones(len(sphere_tris), dtype=bool)
    one[rng.randrange(len(sphere_tris))] = False
    c.shape("broken_pin_hole", sphere_pts, sphere_tris[one], expect="valid")
    # A soup: every triangle its own points, moved by 1e-6 of the size
    # (cracks), a third of them inside out, in random order.
    extent = float(np.max(sphere_pts.max(axis=0) - sphere_pts.min(axis=0)))
    soup = sphere_pts[sphere_tris].reshape(-1, 3)
    soup = soup + np.array([[rng.uniform(-1e-6, 1e-6) * extent for _ in range(3)] for _ in soup])
    tris = np.arange(len(soup)).reshape(-1, 3)
    for t in tris:
        if rng.random() < 1.0 / 3.0:
            t[[1, 2]] = t[[2, 1]]
    order = list(range(len(tris)))
    rng.shuffle(order)
    c.shape("broken_soup", soup, tris[order], fmt="stl", expect="valid")
    # Two interpenetrating shells: their union is meshed.
    shift = np.array([0.5 * extent, 0.0, 0.0])
    pts = np.vstack([sphere_pts, sphere_pts + shift])
    c.shape("broken_intersecting_shells", pts, np.vstack([sphere_tris, sphere_tris + len(sphere_pts)]),
            expect="valid")
    # Two cubes sharing one corner (a bow-tie vertex: the reader merges the coincident corners).
    bp, bt = box(1, 1, 1)
    other = bp - (bp.max(axis=0) - bp.min(axis=0))
    c.shape("broken_bowtie", np.vstack([bp, other]), np.vstack([bt, bt + len(bp)]), expect="valid")
    # An open sheet encloses no volume.
    n = 6
    sheet = np.array([[i / n, j / n, 0.0] for i in range(n + 1) for j in range(n + 1)])
    st = []
    for i in range(n):
        for j in range(n):
            a = i * (n + 1) + j
            st += [[a, a + n + 1, a + n + 2], [a, a + n + 2, a + 1]]
    c.shape("broken_open_sheet", sheet, np.array(st), expect="error", message="no volume")


def mutate_indices(rng, pts, tris):
    tris = tris.copy()
    for _ in range(rng.choice([1, 3])):
        t, k = rng.randrange(len(tris)), rng.randrange(3)
        kind = rng.choice(["in", "out", "negative"])
        tris[t][k] = rng.randrange(len(pts)) if kind == "in" else (
            len(pts) + rng.randrange(1000) if kind == "out" else -1 - rng.randrange(1000))
    return tris


def random_cases(c, data, rng):
    bases = {
        "cube": read_vtp(os.path.join(data, "cube_coarse.vtp")),
        "sphere": read_vtp(os.path.join(data, "sphere.vtp")),
        "schonhardt": schonhardt(-25.0),
    }
    formats = list(WRITERS)
    for base, (pts, tris) in bases.items():
        extent = float(np.max(pts.max(axis=0) - pts.min(axis=0)))
        # Index corruption, in the formats that carry ids.
        for i in range(4):
            fmt = rng.choice(["vtp", "obj", "ply", "ply-ascii", "vtk"])
            c.shape("%s_ids_%d" % (base, i), pts, mutate_indices(rng, pts, tris), fmt, expect="any")
        # Coordinate noise: invisible, moderate, large.
        for sigma in (1e-9, 1e-4, 1e-1):
            noisy = pts + np.array([[rng.gauss(0, sigma * extent) for _ in range(3)] for _ in pts])
            fmt = rng.choice(["vtp", "stl", "ply", "obj"])
            c.shape("%s_noise_%g" % (base, sigma), noisy, tris, fmt, expect="any")
        # Truncated and bit-flipped files of every format.
        for fmt in formats:
            clean = os.path.join(c.out, "_clean_%s.%s" % (base, EXTENSION[fmt]))
            WRITERS[fmt](pts, tris, clean)
            raw = open(clean, "rb").read()
            os.remove(clean)
            cut = int(len(raw) * rng.uniform(0.05, 0.95))
            path = c.path("%s_truncated_%s" % (base, fmt), EXTENSION[fmt])
            open(path, "wb").write(raw[:cut])
            c.add(os.path.basename(path).rsplit(".", 1)[0], path, FAST, "any")
            flipped = bytearray(raw)
            flips = rng.choice([1, 8, 64])
            for _ in range(flips):
                at = rng.randrange(len(flipped))
                flipped[at] ^= 1 << rng.randrange(8)
            path = c.path("%s_bitflip%d_%s" % (base, flips, fmt), EXTENSION[fmt])
            open(path, "wb").write(bytes(flipped))
            c.add(os.path.basename(path).rsplit(".", 1)[0], path, FAST, "any")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", required=True, help="the repository's Data/ directory")
    ap.add_argument("--out", required=True, help="directory for the corpus (created)")
    ap.add_argument("--seed", type=int, default=17)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    c = Corpus(a.out)
    named_cases(c, a.data)
    broken_cases(c, a.data, random.Random(a.seed + 26))
    random_cases(c, a.data, random.Random(a.seed))
    with open(os.path.join(a.out, "manifest.json"), "w") as f:
        json.dump(c.cases, f, indent=1)
    print("%d cases in %s" % (len(c.cases), a.out))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Generate the test/benchmark input data of the ODT mesher.

Usage:
    python3 Data/generate_data.py [OUTDIR]      (Debian 12 /usr/bin/python3)
    pvpython Data/generate_data.py [OUTDIR]

OUTDIR defaults to the directory holding this script.  The output is
deterministic: every run writes the same bytes.

Surfaces (.vtp): closed, 2-manifold, triangles only, consistently oriented with
outward normals, no duplicate points:
    cube.vtp, cube_coarse.vtp, sphere.vtp, lshape.vtp, torus.vtp, thin_thick.vtp
A CAD part as a CAD program exports it (binary .stl, made with Gmsh's OpenCASCADE kernel):
    bracket.stl
Density grids (.vti, float64 point array "Density", active scalars):
    cube_fig8_density.vti, sphere_r2_density.vti

All files are written in *inline* binary mode (SetDataModeToBinary), never in
appended mode: ParaView 5.11's XML reader, linked against Debian 12's expat,
fails on appended-mode raw data.  See Data/README.md and Data/check_data.py.
"""

import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints, VTK_DOUBLE
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter


# --------------------------------------------------------------------------- #
# Helpers
# --------------------------------------------------------------------------- #
class LatticeSurface:
    """Triangle surface whose vertices live on an integer lattice.

    Vertices are keyed by their integer lattice coordinates, so a vertex shared
    by several faces (edges and corners of a box) is created exactly once and
    the surface is watertight by construction.
    """

    def __init__(self):
        self.index = {}   # lattice key -> point id (insertion order = id)
        self.keys = []
        self.tris = []

    def vid(self, key):
        key = tuple(int(k) for k in key)
        i = self.index.get(key)
        if i is None:
            i = len(self.keys)
            self.index[key] = i
            self.keys.append(key)
        return i

    def add_face(self, origin, u, v, ni, nj, skip=None):
        """Grid of ni x nj unit squares spanned by lattice vectors u, v.

        u x v must point OUTWARD.  The corners (origin + a u + b v) are visited
        counter-clockwise seen from outside.  Each square is split along one
        of its diagonals following a global 3D checkerboard: the diagonal runs
        through the square's lattice-minimal corner iff the coordinate sum of
        that corner is even.  (u and v are positive axis directions here, so
        the corner at (a, b) is the minimal one.)  The pattern is therefore
        invariant under the symmetries of the shapes (all extents are even).
        """
        o = np.asarray(origin, dtype=np.int64)
        u = np.asarray(u, dtype=np.int64)
        v = np.asarray(v, dtype=np.int64)
        for b in range(nj):
            for a in range(ni):
                if skip is not None and skip(a, b):
                    continue
                p0 = o + a * u + b * v
                p1 = p0 + u
                p2 = p0 + u + v
                p3 = p0 + v
                i0, i1, i2, i3 = (self.vid(p) for p in (p0, p1, p2, p3))
                if int(p0.sum()) % 2 == 0:   # diagonal p0-p2
                    self.tris.append((i0, i1, i2))
                    self.tris.append((i0, i2, i3))
                else:                        # diagonal p1-p3
                    self.tris.append((i0, i1, i3))
                    self.tris.append((i1, i2, i3))

    def arrays(self, to_coords):
        keys = np.array(self.keys, dtype=np.int64)
        pts = to_coords(keys)
        return np.ascontiguousarray(pts, dtype=np.float64), np.array(self.tris, dtype=np.int64)


def make_polydata(points, tris):
    points = np.ascontiguousarray(points, dtype=np.float64)
    tris = np.ascontiguousarray(tris, dtype=np.int64)
    vpts = vtkPoints()
    vpts.SetDataType(VTK_DOUBLE)
    vpts.SetData(numpy_to_vtk(points, deep=True))
    offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtk(offsets, deep=True), numpy_to_vtk(tris.ravel(), deep=True))
    pd = vtkPolyData()
    pd.SetPoints(vpts)
    pd.SetPolys(cells)
    return pd


def configure_writer(w, filename, data):
    w.SetFileName(filename)
    w.SetInputData(data)
    w.SetDataModeToBinary()        # inline base64 binary -- NOT appended
    w.SetCompressorTypeToZLib()    # deterministic for a given zlib
    w.SetHeaderTypeToUInt64()
    w.SetByteOrderToLittleEndian()
    if w.Write() != 1:
        raise RuntimeError("failed to write " + filename)


def write_vtp(filename, points, tris):
    configure_writer(vtkXMLPolyDataWriter(), filename, make_polydata(points, tris))


def write_vti(filename, dims, origin, spacing, values):
    """values: numpy array of shape (nz, ny, nx), i.e. x varies fastest."""
    img = vtkImageData()
    img.SetDimensions(*dims)
    img.SetOrigin(*origin)
    img.SetSpacing(*spacing)
    arr = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64).ravel(), deep=True)
    arr.SetName("Density")
    img.GetPointData().AddArray(arr)
    img.GetPointData().SetActiveScalars("Density")
    configure_writer(vtkXMLImageDataWriter(), filename, img)


# --------------------------------------------------------------------------- #
# Surfaces
# --------------------------------------------------------------------------- #
def box_surface(n):
    """Cube (-1,1)^3 with an n x n grid of squares per face (n even)."""
    s = LatticeSurface()
    e = np.eye(3, dtype=np.int64)
    for axis in range(3):
        b, c = (axis + 1) % 3, (axis + 2) % 3      # e_b x e_c = +e_axis
        # low side: outward -e_axis -> (u, v) = (e_c, e_b)
        s.add_face(np.zeros(3, np.int64), e[c], e[b], n, n)
        # high side: outward +e_axis -> (u, v) = (e_b, e_c)
        s.add_face(n * e[axis], e[b], e[c], n, n)
    # x = (2 k - n) / n, correctly rounded and exactly antisymmetric
    return s.arrays(lambda k: (2.0 * k - n) / n)


def lshape_surface():
    """[-1,1]x[-1,1]x[-0.5,0.5] minus [0,1]x[0,1]x[-0.5,0.5], spacing 1/8.

    Lattice: x = -1 + i/8 (i = 0..16), y = -1 + j/8 (j = 0..16),
    z = -0.5 + k/8 (k = 0..8); the removed quadrant is i >= 8 and j >= 8.
    """
    s = LatticeSurface()
    X = (1, 0, 0)
    Y = (0, 1, 0)
    Z = (0, 0, 1)
    notch_xy = lambda a, b: a >= 8 and b >= 8     # noqa: E731 (a, b) = (x, y)
    notch_yx = lambda a, b: a >= 8 and b >= 8     # noqa: E731 (a, b) = (y, x)
    s.add_face((0, 0, 8), X, Y, 16, 16, skip=notch_xy)   # top z=+0.5, +z
    s.add_face((0, 0, 0), Y, X, 16, 16, skip=notch_yx)   # bottom z=-0.5, -z
    s.add_face((0, 0, 0), Z, Y, 8, 16)     # x=-1, y in [-1,1], -x
    s.add_face((16, 0, 0), Y, Z, 8, 8)     # x=+1, y in [-1,0], +x
    s.add_face((8, 8, 0), Y, Z, 8, 8)      # x= 0, y in [ 0,1], +x (re-entrant)
    s.add_face((0, 0, 0), X, Z, 16, 8)     # y=-1, x in [-1,1], -y
    s.add_face((0, 16, 0), Z, X, 8, 8)     # y=+1, x in [-1,0], +y
    s.add_face((8, 8, 0), Z, X, 8, 8)      # y= 0, x in [ 0,1], +y (re-entrant)
    return s.arrays(lambda k: np.column_stack((k[:, 0] / 8.0 - 1.0,
                                               k[:, 1] / 8.0 - 1.0,
                                               k[:, 2] / 8.0 - 0.5)))


def thin_thick_surface():
    """A thick block with a thin plate (fin) attached: one closed surface.

    Block [-1,1]^3, fin [1,2.6] x [-0.8,0.8] x [-0.1,0.1] on the block's
    x = +1 face (thickness 0.2: local feature size 0.1 inside the fin, about
    1 in the block).  Lattice with per-axis tick tables: x = -1 + 0.25 i
    (i = 0..8) then 1 + 0.2 (i - 8) (i = 8..16); y = -1 + 0.2 j (j = 0..10);
    z ticks -1, -0.75, -0.5, -0.25, -0.1, 0.1, 0.25, 0.5, 0.75, 1 (k = 0..9).
    The fin is i = 8..16, j = 1..9, k = 4..5.
    """
    s = LatticeSurface()
    X = (1, 0, 0)
    Y = (0, 1, 0)
    Z = (0, 0, 1)
    # block (outward: u x v)
    s.add_face((0, 0, 0), Z, Y, 9, 10)                      # x = -1, -x
    s.add_face((8, 0, 0), Y, Z, 10, 9,                      # x = +1, +x, minus the fin's root
               skip=lambda a, b: 1 <= a < 9 and b == 4)
    s.add_face((0, 0, 0), X, Z, 8, 9)                       # y = -1, -y
    s.add_face((0, 10, 0), Z, X, 9, 8)                      # y = +1, +y
    s.add_face((0, 0, 0), Y, X, 10, 8)                      # z = -1, -z
    s.add_face((0, 0, 9), X, Y, 8, 10)                      # z = +1, +z
    # fin
    s.add_face((8, 1, 5), X, Y, 8, 8)                       # top z = 0.1, +z
    s.add_face((8, 1, 4), Y, X, 8, 8)                       # bottom z = -0.1, -z
    s.add_face((8, 1, 4), X, Z, 8, 1)                       # y = -0.8, -y
    s.add_face((8, 9, 4), Z, X, 1, 8)                       # y = +0.8, +y
    s.add_face((16, 1, 4), Y, Z, 8, 1)                      # tip x = 2.6, +x
    xs = np.array([-1.0 + 0.25 * i for i in range(9)] + [1.0 + 0.2 * (i - 8) for i in range(9, 17)])
    ys = np.array([-1.0 + 0.2 * j for j in range(11)])
    zs = np.array([-1.0, -0.75, -0.5, -0.25, -0.1, 0.1, 0.25, 0.5, 0.75, 1.0])
    return s.arrays(lambda k: np.column_stack((xs[k[:, 0]], ys[k[:, 1]], zs[k[:, 2]])))


def icosphere(levels):
    phi = (1.0 + math.sqrt(5.0)) / 2.0
    verts = [(-1, phi, 0), (1, phi, 0), (-1, -phi, 0), (1, -phi, 0),
             (0, -1, phi), (0, 1, phi), (0, -1, -phi), (0, 1, -phi),
             (phi, 0, -1), (phi, 0, 1), (-phi, 0, -1), (-phi, 0, 1)]
    pts = [np.array(p, dtype=np.float64) / math.sqrt(1.0 + phi * phi) for p in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
             (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
             (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
             (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    # enforce outward orientation of the base (convex) polyhedron
    fixed = []
    for a, b, c in faces:
        n = np.cross(pts[b] - pts[a], pts[c] - pts[a])
        fixed.append((a, b, c) if np.dot(n, pts[a] + pts[b] + pts[c]) > 0 else (a, c, b))
    faces = fixed
    for _ in range(levels):
        mid = {}

        def midpoint(i, j):
            key = (i, j) if i < j else (j, i)
            m = mid.get(key)
            if m is None:
                p = pts[i] + pts[j]
                pts.append(p / math.sqrt(float(np.dot(p, p))))
                m = len(pts) - 1
                mid[key] = m
            return m

        new = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    return np.array(pts), np.array(faces, dtype=np.int64)


def torus_surface(R=0.7, r=0.3, nu=48, nv=18):
    """u: around the z axis (major circle), v: around the tube (minor)."""
    pts = np.empty((nu * nv, 3))
    for j in range(nv):
        v = 2.0 * math.pi * j / nv
        for i in range(nu):
            u = 2.0 * math.pi * i / nu
            rho = R + r * math.cos(v)
            pts[j * nu + i] = (rho * math.cos(u), rho * math.sin(u), r * math.sin(v))
    pid = lambda i, j: (j % nv) * nu + (i % nu)   # noqa: E731
    tris = []
    # dP/du x dP/dv points outward, so (i,j),(i+1,j),(i+1,j+1),(i,j+1) is CCW
    for j in range(nv):
        for i in range(nu):
            p0, p1, p2, p3 = pid(i, j), pid(i + 1, j), pid(i + 1, j + 1), pid(i, j + 1)
            if (i + j) % 2 == 0:
                tris += [(p0, p1, p2), (p0, p2, p3)]
            else:
                tris += [(p0, p1, p3), (p1, p2, p3)]
    return pts, np.array(tris, dtype=np.int64)


def cad_cylinder_surface(n=48, radius=0.5, height=2.0):
    """A cylinder tessellated like a CAD export, i.e. badly: n long thin side
    triangles pairs at uneven angular spacing (aspect ratio ~30) and caps that
    are fans of slivers from one rim vertex. Its rims are sharp edges."""
    angles = [2.0 * math.pi * (i + 0.4 * math.sin(6.0 * math.pi * i / n)) / n for i in range(n)]
    pts = np.array([(radius * math.cos(a), radius * math.sin(a), z)
                    for z in (-0.5 * height, 0.5 * height) for a in angles])
    tris = []
    for i in range(1, n - 1):
        tris.append((0, i + 1, i))                  # bottom cap, facing -z
        tris.append((n, n + i, n + i + 1))          # top cap, facing +z
    for i in range(n):
        j = (i + 1) % n
        tris += [(i, j, n + j), (i, n + j, n + i)]  # side, facing out
    return pts, np.array(tris, dtype=np.int64)


# --------------------------------------------------------------------------- #
# Density grids
# --------------------------------------------------------------------------- #
GRID_N = 45
GRID_ORIGIN = (-1.1, -1.1, -1.1)
GRID_SPACING = (0.05, 0.05, 0.05)


def write_stl(filename, points, tris):
    """Binary STL, as a CAD program exports a part (float32 coordinates, no connectivity: the reader merges the
    corners by their coordinates)."""
    from vtkmodules.vtkIOGeometry import vtkSTLWriter
    w = vtkSTLWriter()
    w.SetInputData(make_polydata(points, tris))
    w.SetFileTypeToBinary()
    w.SetFileName(filename)
    if not w.Write():
        raise RuntimeError("cannot write " + filename)


def orient_outward(pts, tris):
    """Consistently oriented (neighbours traverse their shared edge in opposite directions), outward (positive
    enclosed volume); the surface must be closed and manifold."""
    tris = tris.copy()
    edges = {}
    for f, t in enumerate(tris):
        for k in range(3):
            a, b = int(t[k]), int(t[(k + 1) % 3])
            edges.setdefault((min(a, b), max(a, b)), []).append(f)
    assert all(len(v) == 2 for v in edges.values()), "not closed and manifold"
    done = np.zeros(len(tris), bool)
    for seed in range(len(tris)):
        if done[seed]:
            continue
        done[seed] = True
        stack = [seed]
        while stack:
            f = stack.pop()
            t = tris[f]
            for k in range(3):
                a, b = int(t[k]), int(t[(k + 1) % 3])
                g = [x for x in edges[(min(a, b), max(a, b))] if x != f][0]
                if done[g]:
                    continue
                u = tris[g]
                same = any(int(u[m]) == a and int(u[(m + 1) % 3]) == b for m in range(3))
                if same:
                    tris[g] = u[::-1]
                done[g] = True
                stack.append(g)
    a, b, c = (pts[tris[:, k]] for k in range(3))
    if np.einsum("ij,ij->i", a, np.cross(b, c)).sum() < 0:
        tris = tris[:, ::-1].copy()
    return tris

def bracket_surface():
    """An L-bracket in mm (CAD part): base 80 x 40 x 8, upright 8 x 40 x 50, a fillet r 6 in the inner corner,
    two mounting holes d 8.5 in the base, one d 10 in the upright; tessellated as a CAD export would."""
    import gmsh  # python3-gmsh (scripts/setup-debian.sh); only this part needs it
    gmsh.initialize(["-noenv"])
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.model.add("bracket")
    occ = gmsh.model.occ
    base = occ.addBox(0, 0, 0, 80, 40, 8)
    upright = occ.addBox(0, 0, 0, 8, 40, 58)
    body, _ = occ.fuse([(3, base)], [(3, upright)])
    occ.synchronize()
    # the inner corner edge at x = 8, z = 8, along y
    corner = gmsh.model.getEntitiesInBoundingBox(7.9, -1, 7.9, 8.1, 41, 8.1, 1)
    vol = body[0][1]
    filleted = occ.fillet([vol], [c[1] for c in corner], [6.0])
    occ.synchronize()
    vol = filleted[0][1]
    holes = [occ.addCylinder(25, 20, -1, 0, 0, 10, 4.25), occ.addCylinder(60, 20, -1, 0, 0, 10, 4.25),
             occ.addCylinder(-1, 20, 38, 10, 0, 0, 5.0)]
    cut, _ = occ.cut([(3, vol)], [(3, h) for h in holes])
    occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", 16.0)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.5)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 12)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.model.mesh.generate(2)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    coords = coords.reshape(-1, 3)
    index = {int(t): i for i, t in enumerate(tags)}
    tris = []
    for dim, surf in gmsh.model.getEntities(2):
        types, _, nodes = gmsh.model.mesh.getElements(dim, surf)
        for t, n in zip(types, nodes):
            assert t == 2
            tris.extend(n.reshape(-1, 3).tolist())
    gmsh.finalize()
    tris = np.array([[index[int(v)] for v in t] for t in tris], dtype=np.int64)
    used = np.unique(tris)
    remap = -np.ones(len(coords), dtype=np.int64); remap[used] = np.arange(len(used))
    return coords[used], orient_outward(coords[used], remap[tris])

def grid_coords():
    """Point coordinates as VTK computes them: origin + index * spacing.
    Returns X, Y, Z of shape (nz, ny, nx)."""
    c = [GRID_ORIGIN[a] + np.arange(GRID_N) * GRID_SPACING[a] for a in range(3)]
    Z, Y, X = np.meshgrid(c[2], c[1], c[0], indexing="ij")
    return X, Y, Z


def fig8_density(X, Y, Z):
    return (np.exp(-20.0 * (X * X + Y * Y + Z * Z))
            + 0.05 * np.sin(np.pi * X) ** 2 * np.sin(np.pi * Y) ** 2 * np.sin(np.pi * Z) ** 2)


def r2_density(X, Y, Z):
    return X * X + Y * Y + Z * Z


# --------------------------------------------------------------------------- #
def main(argv):
    outdir = argv[1] if len(argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(outdir, exist_ok=True)
    out = lambda name: os.path.join(outdir, name)   # noqa: E731

    surfaces = [
        ("cube.vtp", box_surface(20)),
        ("cube_coarse.vtp", box_surface(6)),
        ("sphere.vtp", icosphere(3)),
        ("lshape.vtp", lshape_surface()),
        ("torus.vtp", torus_surface()),
        ("cad_cylinder.vtp", cad_cylinder_surface()),
        ("thin_thick.vtp", thin_thick_surface()),
    ]
    for name, (pts, tris) in surfaces:
        write_vtp(out(name), pts, tris)
        print("wrote %-24s %6d points %6d triangles" % (name, len(pts), len(tris)))

    try:
        bracket = bracket_surface()
    except ImportError:
        print("skipped bracket.stl: no gmsh module (python3-gmsh; pvpython has none): use /usr/bin/python3")
    else:
        write_stl(out("bracket.stl"), *bracket)
        print("wrote %-24s %6d points %6d triangles" % ("bracket.stl", len(bracket[0]), len(bracket[1])))

    X, Y, Z = grid_coords()
    dims = (GRID_N, GRID_N, GRID_N)
    for name, f in (("cube_fig8_density.vti", fig8_density),
                    ("sphere_r2_density.vti", r2_density)):
        vals = f(X, Y, Z)
        write_vti(out(name), dims, GRID_ORIGIN, GRID_SPACING, vals)
        print("wrote %-24s %dx%dx%d points, Density in [%.6g, %.6g]"
              % ((name,) + dims + (vals.min(), vals.max())))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Round trips of odtmesh's output formats through meshio, Gmsh and VTK's readers.

    /usr/bin/python3 Testing/Python/test_formats.py --odtmesh PATH/odtmesh --data DATA_DIR
        --tmp DIR [--venv DIR]

Meshes Data/cube_coarse.vtp with a FaceNumber cell array (the cube's six
faces numbered 1..6) as boundary tags (--boundary-id-array), the same seed
for every format, and writes .vtu, .vtk, .msh (4.1 and --msh22), .inp, .mesh
and .exo. Then, for each file:
- meshio reads it, both Debian's python3-meshio and meshio's current PyPI
  release (installed into the venv DIR on first use; skipped with a message
  when pip cannot install it), with the same points (bit for bit) and
  tetrahedra as the .vtu, and the boundary tags where the format has them:
  the triangles of each tag (.msh, .mesh) or the nodes of each set (.inp,
  .exo) are those of the cube face with that number; the .vtu's StopReason
  decodes to the reason odtmesh printed;
- Gmsh (python3-gmsh) reads both .msh files with 6 physical surfaces and 1
  physical volume, named Boundary1..6 and Region1, with the right number of
  elements in each;
- the .exo side sets (read with netCDF4, sides decoded with the Exodus II
  manual's tetrahedron side table) and the .inp element surfaces (decoded
  with the Abaqus manual's C3D4 face table) are the faces of each tag;
- VTK's readers (ParaView's) read the .vtu, .vtk and .exo.
Prints one line per check; exits with status 1 if any fails.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import traceback

# meshio's current release on PyPI (checked 2026-12-15); Debian 12's
# python3-meshio is a later GitHub snapshot that reports 5.0.0.
MESHIO_PYPI = "5.3.5"

# Exodus II manual (Schoof & Yarberry, SAND92-2137), tetrahedron side
# numbering, 1-based nodes.
EXODUS_TET_SIDES = {1: (1, 2, 4), 2: (2, 3, 4), 3: (1, 4, 3), 4: (1, 3, 2)}
# Abaqus Analysis User's Manual, C3D4 face numbering, 1-based nodes.
ABAQUS_TET_FACES = {1: (1, 2, 3), 2: (1, 4, 2), 3: (2, 4, 3), 4: (3, 4, 1)}


# ------------------------------------------------ meshio, in either Python
def meshio_summary(path):
    """What meshio reads from `path`, as plain JSON-able data."""
    import meshio
    import numpy as np
    m = meshio.read(path)
    out = {"points": np.asarray(m.points, dtype=float).tolist(), "tetra": [], "triangles": {}, "point_sets": {},
           "cell_sets": sorted(m.cell_sets.keys()), "field_data": {}}
    tag_keys = [k for k in ("gmsh:physical", "medit:ref") if k in m.cell_data]
    for i, block in enumerate(m.cells):
        if block.type == "tetra":
            out["tetra"] += np.asarray(block.data).tolist()
        elif block.type == "triangle" and tag_keys:
            tags = np.asarray(m.cell_data[tag_keys[0]][i]).tolist()
            for tri, tag in zip(np.asarray(block.data).tolist(), tags):
                out["triangles"].setdefault(str(int(tag)), []).append(sorted(int(v) for v in tri))
    for name, ids in m.point_sets.items():
        out["point_sets"][name] = sorted(int(v) for v in np.asarray(ids).ravel())
    if "StopReason" in m.field_data:
        out["field_data"]["StopReason"] = bytes(np.asarray(m.field_data["StopReason"], dtype=np.uint8)).decode()
    out["version"] = meshio.__version__
    return out


def meshio_main(paths):
    result = {}
    for p in paths:
        try:
            result[p] = meshio_summary(p)
        except Exception as e:  # noqa: BLE001 - reported as a failed check
            result[p] = {"error": "%s: %s" % (type(e).__name__, e)}
    json.dump(result, sys.stdout)
    return 0


if __name__ == "__main__" and len(sys.argv) > 1 and sys.argv[1] == "--meshio-summary":
    sys.exit(meshio_main(sys.argv[2:]))

import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkIntArray  # noqa: E402
from vtkmodules.vtkIOXML import (vtkXMLPolyDataReader, vtkXMLPolyDataWriter,  # noqa: E402
                                 vtkXMLUnstructuredGridReader)
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader  # noqa: E402
from vtkmodules.vtkIOExodus import vtkExodusIIReader  # noqa: E402

from odt_test_support import check, run, summary  # noqa: E402


def cube_face(v):
    """1..6: the cube face of a point or normal (axis of its largest |component|, and its sign)."""
    axis = int(np.argmax(np.abs(v)))
    return 1 + 2 * axis + (1 if v[axis] > 0 else 0)


def write_tagged_cube(data, path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(data, "cube_coarse.vtp"))
    r.Update()
    cube = r.GetOutput()
    pts = vtk_to_numpy(cube.GetPoints().GetData())
    tags = vtkIntArray()
    tags.SetName("FaceNumber")
    for c in range(cube.GetNumberOfCells()):
        ids = [cube.GetCell(c).GetPointId(k) for k in range(3)]
        tags.InsertNextValue(cube_face(pts[ids].mean(axis=0)))
    cube.GetCellData().AddArray(tags)
    w = vtkXMLPolyDataWriter()
    w.SetInputData(cube)
    w.SetDataModeToBinary()
    w.SetFileName(path)
    w.Write()


def read_vtu(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(float)
    conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 4)
    return g, pts, conn


def expected_tags(pts, tets):
    """{tag: set of sorted vertex triples}: the boundary faces of the mesh, by the cube face of their normal."""
    faces = {}
    for t in tets:
        for a, b, c in ((0, 1, 3), (1, 2, 3), (2, 0, 3), (0, 2, 1)):
            key = tuple(sorted((int(t[a]), int(t[b]), int(t[c]))))
            faces.setdefault(key, []).append((int(t[a]), int(t[b]), int(t[c])))
    tags = {}
    for key, uses in faces.items():
        if len(uses) == 1:
            a, b, c = uses[0]
            normal = np.cross(pts[b] - pts[a], pts[c] - pts[a])
            tags.setdefault(cube_face(normal), set()).add(key)
    return tags


def as_sets(triangles):
    return {int(k): set(tuple(t) for t in v) for k, v in triangles.items()}


def vertices_of(tags):
    return {k: sorted({v for tri in tris for v in tri}) for k, tris in tags.items()}


# --------------------------------------------------------------- the checks
def check_meshio(label, summaries, files, pts, tets, tags, stop_reason):
    verts = vertices_of(tags)
    for ext, path in files.items():
        s = summaries.get(path, {"error": "not read"})
        what = "%s reads %s" % (label, os.path.basename(path))
        if not check("error" not in s, what, s.get("error", "")):
            continue
        check(np.array_equal(np.asarray(s["points"]), pts), "%s: the .vtu's points, bit for bit" % what)
        check(np.array_equal(np.asarray(s["tetra"]), tets), "%s: the .vtu's %d tetrahedra, same order" % (what, len(tets)),
              "got %d" % len(s["tetra"]))
        if ext in ("msh", "msh22", "mesh"):
            got = as_sets(s["triangles"])
            check(got == tags, "%s: the triangles of each tag 1..6 are the faces of that cube face" % what,
                  "tags %s, sizes %s vs %s" % (sorted(got), [len(got[k]) for k in sorted(got)],
                                               [len(tags[k]) for k in sorted(tags)]))
        if ext in ("inp", "exo"):
            got = {int(n[len("Boundary"):]): v for n, v in s["point_sets"].items() if re.fullmatch(r"Boundary\d+", n)}
            check(got == verts, "%s: node sets Boundary1..6 are the vertices of each cube face" % what,
                  "sets %s" % sorted(s["point_sets"]))
        if ext == "inp":
            check("Region1" in s["cell_sets"], "%s: element set Region1" % what, str(s["cell_sets"][:8]))
        if ext == "vtu":
            check(s["field_data"].get("StopReason") == stop_reason,
                  "%s: StopReason (UTF-8 bytes) decodes to %r" % (what, stop_reason),
                  repr(s["field_data"].get("StopReason")))


def check_gmsh(files, tets, tags):
    import gmsh
    for ext in ("msh", "msh22"):
        path = files[ext]
        gmsh.initialize()
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.open(path)
            groups = sorted(gmsh.model.getPhysicalGroups())
            want = sorted([(2, k) for k in tags] + [(3, 1)])
            check(groups == want, "Gmsh reads %s: physical groups %s" % (os.path.basename(path), want), str(groups))
            names = {(d, t): gmsh.model.getPhysicalName(d, t) for d, t in groups}
            check(all(names[(2, k)] == "Boundary%d" % k for k in tags if (2, k) in names)
                  and names.get((3, 1)) == "Region1",
                  "Gmsh reads %s: physical names Boundary<id>, Region1" % os.path.basename(path), str(names))
            counts = {}
            for d, t in groups:
                counts[(d, t)] = sum(len(gmsh.model.mesh.getElements(d, e)[1][0])
                                     for e in gmsh.model.getEntitiesForPhysicalGroup(d, t))
            want_counts = {(2, k): len(v) for k, v in tags.items()}
            want_counts[(3, 1)] = len(tets)
            check(counts == want_counts, "Gmsh reads %s: elements per physical group" % os.path.basename(path),
                  "got %s, expected %s" % (counts, want_counts))
        finally:
            gmsh.finalize()


def check_exodus_sides(path, tets, tags):
    import netCDF4
    with netCDF4.Dataset(path) as nc:
        nc.set_auto_mask(False)
        ids = [int(v) for v in nc.variables["ss_prop1"][:]]
        names = [b"".join(c).decode().rstrip("\0") for c in nc.variables["ss_names"][:]]
        conn = np.asarray(nc.variables["connect1"][:]) - 1
        got = {}
        for i, sid in enumerate(ids):
            elems = np.asarray(nc.variables["elem_ss%d" % (i + 1)][:]) - 1
            sides = np.asarray(nc.variables["side_ss%d" % (i + 1)][:])
            got[sid] = {tuple(sorted(int(conn[e][n - 1]) for n in EXODUS_TET_SIDES[int(s)]))
                        for e, s in zip(elems, sides)}
    check(sorted(names) == sorted("Boundary%d" % k for k in tags), "Exodus side set names Boundary1..6", str(names))
    check(got == tags, "Exodus side sets (element, side) are the faces of each cube face",
          "sizes %s" % {k: len(v) for k, v in got.items()})


def check_abaqus_surfaces(path, tets, tags):
    text = open(path).read()
    elsets = {}
    for name, body in re.findall(r"^\*ELSET, ELSET=(\S+)\n((?:[^*].*\n)*)", text, re.MULTILINE):
        elsets[name] = [int(v) for v in re.findall(r"\d+", body)]
    got = {}
    for name, body in re.findall(r"^\*SURFACE, NAME=Boundary(\d+), TYPE=ELEMENT\n((?:[^*].*\n)*)", text, re.MULTILINE):
        faces = set()
        for elset, side in re.findall(r"^(\S+), S(\d)$", body, re.MULTILINE):
            for e in elsets[elset]:
                faces.add(tuple(sorted(int(tets[e - 1][n - 1]) for n in ABAQUS_TET_FACES[int(side)])))
        got[int(name)] = faces
    check(got == tags, "Abaqus element surfaces Boundary1..6 (element sets + S1..S4) are the faces of each cube face",
          "sizes %s" % {k: len(v) for k, v in got.items()})


def check_vtk_readers(files, tets):
    r = vtkUnstructuredGridReader()
    r.SetFileName(files["vtk"])
    r.Update()
    g = r.GetOutput()
    reason = g.GetFieldData().GetAbstractArray("StopReason")
    check(g.GetNumberOfCells() == len(tets), "VTK's legacy reader reads the .vtk: %d cells" % len(tets),
          "got %d" % g.GetNumberOfCells())
    check(reason is not None and reason.GetDataTypeAsString() == "unsigned char",
          "the .vtk's StopReason is an unsigned char array (not text)")
    e = vtkExodusIIReader()
    e.SetFileName(files["exo"])
    e.UpdateInformation()
    e.Update()
    block = e.GetOutput().GetBlock(0).GetBlock(0)
    check(block is not None and block.GetNumberOfCells() == len(tets),
          "VTK's Exodus reader reads the .exo: element block with %d cells" % len(tets),
          "got %s" % (block.GetNumberOfCells() if block else None))


def pypi_meshio(venv):
    """The venv's python with meshio MESHIO_PYPI, installed on first use; None (with a message) if impossible."""
    python = os.path.join(venv, "bin", "python")
    probe = [python, "-c", "import meshio, sys; sys.exit(meshio.__version__ != %r)" % MESHIO_PYPI]
    if os.path.exists(python) and subprocess.run(probe).returncode == 0:
        return python
    shutil.rmtree(venv, ignore_errors=True)
    p = run([sys.executable, "-m", "venv", "--system-site-packages", venv])
    if p.returncode == 0:
        p = run([os.path.join(venv, "bin", "pip"), "install", "--disable-pip-version-check", "-q",
                 "meshio==%s" % MESHIO_PYPI], timeout=600)
    if p.returncode != 0 or subprocess.run(probe).returncode != 0:
        print("SKIP: meshio %s from PyPI could not be installed into %s (no network?): %s"
              % (MESHIO_PYPI, venv, (p.stderr or "").strip()[-300:]), flush=True)
        return None
    return python


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--odtmesh", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--tmp", required=True, help="directory for the files (emptied first)")
    parser.add_argument("--venv", help="venv for meshio from PyPI (default: TMP/../meshio-venv)")
    args = parser.parse_args()
    tmp = os.path.abspath(args.tmp)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    venv = os.path.abspath(args.venv or os.path.join(tmp, "..", "meshio-venv"))

    surface = os.path.join(tmp, "tagged_cube.vtp")
    write_tagged_cube(args.data, surface)
    files = {}
    stop_reason = None
    for ext, extra in (("vtu", []), ("vtk", []), ("msh", []), ("msh22", ["--msh22"]), ("inp", []), ("mesh", []),
                       ("exo", [])):
        path = os.path.join(tmp, "mesh22.msh" if ext == "msh22" else "mesh." + ext)
        p = run([args.odtmesh, surface, "--boundary-id-array", "FaceNumber", "--points", "150", "--optimizer", "lbfgs",
                 "--max-iterations", "5", "--seed", "3", "-o", path] + extra)
        check(p.returncode == 0 and os.path.isfile(path), "odtmesh -o %s: exit 0, file written" % os.path.basename(path),
              p.stderr.strip()[-300:])
        files[ext] = path
        m = re.search(r"^iterations\s+\d+, stopped: (.*)$", p.stdout, re.MULTILINE)
        if ext == "vtu" and m:
            stop_reason = m.group(1).strip()
    leftovers = [f for f in os.listdir(tmp) if f.startswith(".")]
    check(not leftovers, "no temporary files left next to the outputs", str(leftovers))

    _, pts, tets = read_vtu(files["vtu"])
    tags = expected_tags(pts, tets)
    check(sorted(tags) == [1, 2, 3, 4, 5, 6], "the mesh's boundary has the six cube faces", str(sorted(tags)))

    for name, fn in (("meshio (Debian)", lambda: check_meshio(
                         "meshio %s (Debian)" % __import__("meshio").__version__,
                         json.loads(subprocess.run([sys.executable, __file__, "--meshio-summary"] + list(files.values()),
                                                   stdout=subprocess.PIPE, universal_newlines=True).stdout),
                         files, pts, tets, tags, stop_reason)),
                     ("Gmsh", lambda: check_gmsh(files, tets, tags)),
                     ("Exodus side sets", lambda: check_exodus_sides(files["exo"], tets, tags)),
                     ("Abaqus surfaces", lambda: check_abaqus_surfaces(files["inp"], tets, tags)),
                     ("VTK readers", lambda: check_vtk_readers(files, tets))):
        try:
            fn()
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "%s checks ran without a Python exception" % name)

    python = pypi_meshio(venv)
    if python:
        try:
            p = subprocess.run([python, __file__, "--meshio-summary"] + list(files.values()), stdout=subprocess.PIPE,
                               universal_newlines=True)
            check_meshio("meshio %s (PyPI)" % MESHIO_PYPI, json.loads(p.stdout), files, pts, tets, tags, stop_reason)
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "PyPI meshio checks ran without a Python exception")
    return summary()


if __name__ == "__main__":
    sys.exit(main())

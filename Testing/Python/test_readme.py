#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The README's examples, run as a user would run them, and what the README
says about their output.

    /usr/bin/python3 Testing/Python/test_readme.py --source SOURCE_DIR --build BUILD_DIR --tmp DIR
        [--only NAME] [--pvpython pvpython] [--cmake cmake]

Every fenced code block of README.md has a marker on the line before it:
`<!-- test: NAME -->`, or `<!-- test: skip: REASON -->` for a block that
cannot run in a test (the set-up scripts, a diagram). NAME picks the check
below (EXAMPLES). `--only blocks` checks the markers alone: a block without
a marker, a NAME without a check, or a check whose block has gone all fail,
so that an example added to or dropped from the README cannot go untested.
`--only NAME` runs one example: its block is taken from the README as it is
now (an edit that breaks it fails here), run in a fresh directory that
looks like the repository's root (Data/, Examples/, scripts/ and build/ as
links), by the program the README names (bash, pvpython, /usr/bin/python3,
cmake), and its outputs are checked against the README's claims with the
tolerances stated at each check. Prints one line per check; exit status 1
if any fails.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, run, summary  # noqa: E402

MARKER = re.compile(r"^\s*<!-- test: (.+?) -->\s*$")
FENCE = re.compile(r"^(\s*)```(\S*)\s*$")


def readme_blocks(path):
    """[(marker or None, language, text, line number)] of the fenced blocks, dedented by their fence's indent."""
    lines = open(path, encoding="utf-8").read().splitlines()
    blocks, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, lang, start = m.group(1), m.group(2), i
        j = i + 1
        while j < len(lines) and lines[j].strip() != "```":
            j += 1
        body = [l[len(indent):] if l.startswith(indent) else l.lstrip() for l in lines[i + 1:j]]
        k = start - 1
        while k >= 0 and not lines[k].strip():
            k -= 1
        marker = MARKER.match(lines[k]).group(1) if k >= 0 and MARKER.match(lines[k]) else None
        blocks.append((marker, lang, "\n".join(body) + "\n", start + 1))
        i = j + 1
    return blocks


def block(args, name):
    found = [b for b in readme_blocks(args.readme) if b[0] == name]
    if not check(len(found) == 1, "README.md has one block marked %r" % name, "%d found" % len(found)):
        raise SystemExit(summary())
    return found[0][2]


def workdir(args, name):
    """A fresh directory that looks like the repository's root."""
    d = os.path.join(args.tmp, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for link in ("Data", "Examples", "scripts"):
        os.symlink(os.path.join(args.source, link), os.path.join(d, link))
    os.symlink(args.build, os.path.join(d, "build"))
    return d


def shell_lines(text):
    """The commands of a sh block: one per line, comments and blank lines left out."""
    return [l for l in text.splitlines() if l.strip() and not l.lstrip().startswith("#")]


def run_sh(line, cwd, timeout=600, env=None):
    p = run(["bash", "-c", "set -euo pipefail; " + line], timeout=timeout, cwd=cwd, env=env)
    check(p.returncode == 0, "$ %s: exit status 0" % line, "status %d, stderr %r" % (p.returncode, p.stderr[-400:]))
    return p


# --------------------------------------------------------------------- reading results
def read_vtu(path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def field(mesh, name):
    a = mesh.GetFieldData().GetAbstractArray(name)
    if a is None:
        return None
    if a.GetDataTypeAsString() == "unsigned char" and a.GetNumberOfTuples() > 1:
        return bytes(int(a.GetTuple1(i)) for i in range(a.GetNumberOfTuples())).decode()
    return a.GetTuple1(0) if hasattr(a, "GetTuple1") else a.GetValue(0)


def tets_of(mesh):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pts = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    tets = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4).astype(np.int64)
    return pts, tets


def volumes(pts, tets):
    p0, p1, p2, p3 = (pts[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), p3 - p0) / 6.0


def mean_edge(pts, tets, where):
    """The mean length of the tets' edges whose midpoint satisfies `where`."""
    e = np.unique(np.sort(np.concatenate([tets[:, [a, b]] for a in range(4) for b in range(a + 1, 4)]), axis=1),
                  axis=0)
    mid = 0.5 * (pts[e[:, 0]] + pts[e[:, 1]])
    sel = where(mid)
    return float(np.linalg.norm(pts[e[sel, 0]] - pts[e[sel, 1]], axis=1).mean()) if sel.any() else float("nan")


def check_valid_vtu(path, what):
    """Tetrahedra only, all of positive volume; the mesh, or None."""
    if not check(os.path.isfile(path), "%s: %s written" % (what, os.path.basename(path))):
        return None
    mesh = read_vtu(path)
    pts, tets = tets_of(mesh)
    v = volumes(pts, tets)
    check(len(tets) > 0 and bool(np.all(v > 0)), "%s: tetrahedra of positive volume" % what,
          "%d tets, min volume %.3g" % (len(tets), v.min() if len(v) else 0))
    return mesh


# The quality the README claims, at what tolerance (a different seed, a busy machine: the same mesh quality).
RADIUS_RATIO_TOLERANCE = 0.02
BRACKET_VOLUME = 40455.0  # mm^3, Data/README.md (the polyhedron the STL encloses)
# A remeshed boundary has its vertices on the input surface: the chords of the fillet and holes lose a little.
BRACKET_VOLUME_TOLERANCE = 0.01


def read_msh(path):
    import meshio
    mesh = meshio.read(path)
    tets = mesh.cells_dict.get("tetra")
    return mesh, np.asarray(mesh.points, dtype=np.float64), tets


def check_bracket_msh(path, what):
    """A Gmsh file of the bracket: tetrahedra filling the part's volume, boundary triangles tagged."""
    if not check(os.path.isfile(path), "%s: %s written" % (what, os.path.basename(path))):
        return
    mesh, pts, tets = read_msh(path)
    if not check(tets is not None and len(tets) > 0, "%s: meshio reads tetrahedra" % what):
        return
    v = volumes(pts, np.asarray(tets, dtype=np.int64))
    check(bool(np.all(v > 0)), "%s: every tetrahedron of positive volume" % what, "min %.3g" % v.min())
    total = float(v.sum())
    check(abs(total - BRACKET_VOLUME) <= BRACKET_VOLUME_TOLERANCE * BRACKET_VOLUME,
          "%s: the tets fill the bracket (volume %.0f mm^3 within %g%%)" % (what, BRACKET_VOLUME,
                                                                          100 * BRACKET_VOLUME_TOLERANCE),
          "%.1f" % total)
    tags = mesh.cell_data_dict.get("gmsh:physical", {}).get("triangle")
    check(tags is not None and len(tags) > 0 and int(np.min(tags)) >= 1,
          "%s: boundary triangles tagged (physical surfaces from 1)" % what,
          "none" if tags is None else "tags %s" % sorted(set(int(t) for t in tags))[:10])
    return pts, np.asarray(tets, dtype=np.int64)


# --------------------------------------------------------------------- the examples
def example_cli(args):
    text = block(args, "cli")
    d = workdir(args, "cli")
    lines = shell_lines(text)
    check(len(lines) == 3, "the command-line block has three commands", "%d" % len(lines))
    outputs = {}
    for line in lines:
        outputs[line] = run_sh(line, d)

    # 1. The paper's cube, its 2402 boundary vertices kept, 6607 inside: 9009 vertices (the README's first lines)
    # plus what the improvement inserted and removed; the quality of the Results table's improvement row (mean
    # radius ratio 0.906; dihedral angles in [30, 135] but for a few locked tets).
    mesh = check_valid_vtu(os.path.join(d, "cube.vtu"), "cube.vtu")
    if mesh is not None:
        n = mesh.GetNumberOfPoints()
        expected = 2402 + 6607 + int(field(mesh, "SteinerPoints") or 0) + int(field(mesh, "InsertedPoints") or 0) \
            - int(field(mesh, "RemovedPoints") or 0)
        check(n == expected, "cube.vtu: 2402 + 6607 vertices (9009) + Steiner + inserted - removed",
              "%d vertices, expected %d" % (n, expected))
        rr = field(mesh, "MeanRadiusRatio")
        check(rr is not None and rr >= 0.906 - RADIUS_RATIO_TOLERANCE,
              "cube.vtu: mean radius ratio 0.906 (within %g)" % RADIUS_RATIO_TOLERANCE, "%r" % rr)
        check((field(mesh, "MinDihedralAngle") or 0) >= 20.0, "cube.vtu: no tet below 20 degrees",
              "%r" % field(mesh, "MinDihedralAngle"))
    hist = os.path.join(d, "history.csv")
    if check(os.path.isfile(hist), "history.csv written"):
        rows = [l.split(",") for l in open(hist).read().strip().splitlines()]
        header = [h.strip('"') for h in rows[0]]
        check(all(c in header for c in ("Iteration", "Energy", "RelativeEnergy", "RelativeGradientNorm")),
              "history.csv: the columns the README names", repr(header))
        if "RelativeEnergy" in header and len(rows) > 1:
            first = float(rows[1][header.index("RelativeEnergy")])
            check(abs(first - 1.0) < 1e-9, "history.csv: RelativeEnergy starts at 1", "%r" % first)

    # 2. The automatic density: finer where the part is thin (the fin, x > 1, 0.2 thick) than in the block.
    mesh = check_valid_vtu(os.path.join(d, "part.vtu"), "part.vtu (thin_thick, --auto-density)")
    if mesh is not None:
        pts, tets = tets_of(mesh)
        fin = mean_edge(pts, tets, lambda m: m[:, 0] > 1.2)
        block_ = mean_edge(pts, tets, lambda m: m[:, 0] < 0.5)
        # Measured: 0.70 with the automatic density, 0.92 with a uniform one (the fin's thickness alone
        # shortens its edges a little); 0.8 separates the two.
        check(fin < 0.8 * block_, "part.vtu: the fin's edges shorter than the block's (by 20%% at least)",
              "fin %.4f, block %.4f" % (fin, block_))

    # 3. The CAD part in mm, by edge length: a mesh that fills it; edges near 2.5 where the density is largest
    # (uniform here) and never much above the cap 8.
    got = check_bracket_msh(os.path.join(d, "bracket.msh"), "bracket.msh")
    out = outputs[lines[2]].stdout
    m = re.search(r"^boundary\s+(\d+) vertices, (\d+) triangles \(remeshed\)", out, re.MULTILINE)
    check(m is not None and int(m.group(1)) > 1000, "bracket: the boundary remeshed at the edge length 2.5 "
          "(more than 1000 vertices on its 11700 mm^2)", m.group(0) if m else out[-300:])
    if got:
        pts, tets = got
        h = mean_edge(pts, tets, lambda m: np.ones(len(m), bool))
        check(0.8 * 2.5 <= h <= 1.25 * 2.5, "bracket.msh: mean edge length 2.5 (within 25%)", "%.3f" % h)


EPILOGUE_PV = r'''
# --- test_readme.py: what the example made
import json as _json
from paraview import servermanager as _sm
def _report(_proxy):
    _o = _sm.Fetch(_proxy)
    _fd = _o.GetFieldData()
    _f = {}
    for _i in range(_fd.GetNumberOfArrays()):
        _a = _fd.GetAbstractArray(_i)
        if _a.GetNumberOfTuples() == 1 and hasattr(_a, "GetTuple1"):
            _f[_a.GetName()] = _a.GetTuple1(0)
        elif hasattr(_a, "GetValue") and _a.GetNumberOfValues() == 1:
            _f[_a.GetName()] = str(_a.GetValue(0))
    from vtkmodules.util.numpy_support import vtk_to_numpy as _v
    _pts = _v(_o.GetPoints().GetData()).tolist() if _o.GetPoints() else []
    _tets = _v(_o.GetCells().GetConnectivityArray()).tolist() if _o.GetNumberOfCells() else []
    return dict(points=_o.GetNumberOfPoints(), cells=_o.GetNumberOfCells(), field=_f,
                cell_arrays=[_o.GetCellData().GetArrayName(_i) for _i in range(_o.GetCellData().GetNumberOfArrays())],
                point_arrays=[_o.GetPointData().GetArrayName(_i) for _i in range(_o.GetPointData().GetNumberOfArrays())],
                xyz=_pts, tets=_tets)
_r = _report(mesher)
try:
    _h = history
    _r["history_columns"] = [_h.GetColumnName(_i) for _i in range(_h.GetNumberOfColumns())]
    _r["history_rows"] = _h.GetNumberOfRows()
    _c = _h.GetColumnByName("RelativeEnergy")
    _r["history_first_relative_energy"] = _c.GetValue(0) if _c is not None and _c.GetNumberOfTuples() else None
except NameError:
    pass
open(REPORT_PATH, "w").write(_json.dumps(_r))
'''

# The output arrays README "Output" names.
CELL_ARRAYS = ("RadiusRatio", "MinDihedralAngle", "MaxDihedralAngle", "Volume", "Sliver", "RegionId")
POINT_ARRAYS = ("Density", "BoundaryPoint", "InputPointId")


def run_pvpython(args, name, script):
    d = workdir(args, name)
    report = os.path.join(d, "report.json")
    path = os.path.join(d, "example.py")
    open(path, "w").write(script + EPILOGUE_PV.replace("REPORT_PATH", repr(report)))
    p = run([args.pvpython, "--force-offscreen-rendering", path], timeout=900, cwd=d)
    check(p.returncode == 0, "%s: pvpython runs the README's block" % name,
          "status %d, stderr %r" % (p.returncode, p.stderr[-500:]))
    if not check(os.path.isfile(report), "%s: the example's mesher ran" % name):
        return None
    r = json.load(open(report))
    check(r["cells"] > 0, "%s: the mesher made tetrahedra" % name, "%d" % r["cells"])
    for a in CELL_ARRAYS:
        check(a in r["cell_arrays"], "%s: cell array %s (README 'Output')" % (name, a), repr(r["cell_arrays"]))
    for a in POINT_ARRAYS:
        check(a in r["point_arrays"], "%s: point array %s (README 'Output')" % (name, a), repr(r["point_arrays"]))
    if r["tets"]:
        v = volumes(np.array(r["xyz"]), np.array(r["tets"]).reshape(-1, 4))
        check(bool(np.all(v > 0)), "%s: every tetrahedron of positive volume" % name)
    return r


def example_pvpython_graded(args):
    """The paper's Figure 8: the cube with the density exp(-20|x|^2) + ripple, 4000 interior points."""
    r = run_pvpython(args, "pvpython-graded", block(args, "pvpython-graded"))
    if r is None:
        return
    f = r["field"]
    check(f.get("InteriorPoints") == 4000, "graded: NumberOfInteriorPoints 4000 sampled", "%r" % f.get("InteriorPoints"))
    check(f.get("BoundaryRemeshed") == 1, "graded: RemeshBoundary 1 remeshed the boundary")
    check(f.get("Optimizer") == "GlobalODT" or "Global" in str(f.get("Optimizer")), "graded: Optimizer GlobalODT",
          "%r" % f.get("Optimizer"))
    check(abs(f.get("TotalVolume", 0) - 8.0) < 1e-6 * 8, "graded: the tets fill the cube (volume 8)",
          "%r" % f.get("TotalVolume"))
    # Graded: the edges near the centre (density 1) much shorter than near the corners (density ~0.05 floor).
    pts, tets = np.array(r["xyz"]), np.array(r["tets"]).reshape(-1, 4)
    centre = mean_edge(pts, tets, lambda m: np.linalg.norm(m, axis=1) < 0.3)
    outer = mean_edge(pts, tets, lambda m: np.linalg.norm(m, axis=1) > 1.2)
    check(centre < 0.6 * outer, "graded: edges at the centre shorter than near the corners (by 40% at least)",
          "centre %.4f, corners %.4f" % (centre, outer))
    # Issue 29, item 2: the headline graded example meets the default targets
    # (DensityGradation bounds the Figure 8 density's sizes: without it 0.845,
    # 14.9°, 1719 tets outside the targets).
    cells = len(tets)
    check(f.get("MeanRadiusRatio", 0) >= 0.87, "graded: mean radius ratio >= 0.87", "%r" % f.get("MeanRadiusRatio"))
    check(f.get("MinDihedralAngle", 0) >= 20.0, "graded: no tet below 20 degrees", "%r" % f.get("MinDihedralAngle"))
    check(f.get("TetsOutsideDihedralTargets", cells) <= 0.01 * cells, "graded: at most 1% of the tets outside "
          "[30, 135] degrees", "%r of %d" % (f.get("TetsOutsideDihedralTargets"), cells))
    check(r.get("history_rows", 0) > 1 and "RelativeGradientNorm" in r.get("history_columns", []),
          "graded: the history table (idx=1) has rows and the README's columns", repr(r.get("history_columns")))
    check(r.get("history_first_relative_energy") == 1.0, "graded: RelativeEnergy starts at 1",
          "%r" % r.get("history_first_relative_energy"))


def example_pvpython_auto_density(args):
    """The thin-and-thick part with its density from ODT Sizing Field; it follows the block before it (the
    plugin loaded, paraview.simple imported)."""
    script = block(args, "pvpython-graded") + "\n" + block(args, "pvpython-auto-density")
    r = run_pvpython(args, "pvpython-auto-density", script)
    if r is None:
        return
    f = r["field"]
    check(f.get("InteriorPoints") == 3000, "auto density: NumberOfInteriorPoints 3000 sampled",
          "%r" % f.get("InteriorPoints"))
    check(abs(f.get("TotalVolume", 0) - 8.512) < 0.01 * 8.512, "auto density: the tets fill thin_thick.vtp "
          "(volume 8.512 within 1%)", "%r" % f.get("TotalVolume"))
    pts, tets = np.array(r["xyz"]), np.array(r["tets"]).reshape(-1, 4)
    fin = mean_edge(pts, tets, lambda m: m[:, 0] > 1.2)
    block_ = mean_edge(pts, tets, lambda m: m[:, 0] < 0.5)
    # As for part.vtu above: 0.70 measured with the sizing field, 0.92 with a uniform density.
    check(fin < 0.8 * block_, "auto density: the fin's edges shorter than the block's (by 20% at least)",
          "fin %.4f, block %.4f" % (fin, block_))


EPILOGUE_PY = r'''
# --- test_readme.py: what the example made
import json as _json
open(REPORT_PATH, "w").write(_json.dumps(dict(tets=[int(x) for x in tets.shape],
                                              tags=sorted(set(int(t) for t in tags)),
                                              points=int(len(mesh.points)))))
'''


def example_python_module(args):
    """The plain-Python block, run by the command of its first line (a comment), as the README says."""
    text = block(args, "python-module")
    first = text.splitlines()[0]
    check(first.startswith("# ") and "/usr/bin/python3" in first,
          "python-module: the first line says how to run it, with /usr/bin/python3", first)
    command = first[2:].strip()
    script = command.split()[-1]
    d = workdir(args, "python-module")
    report = os.path.join(d, "report.json")
    open(os.path.join(d, script), "w").write(text + EPILOGUE_PY.replace("REPORT_PATH", repr(report)))
    run_sh(command, d)
    check(os.path.isfile(os.path.join(d, "cube.msh")), "python-module: cube.msh written")
    if not check(os.path.isfile(report), "python-module: the block ran to its end"):
        return
    r = json.load(open(report))
    check(len(r["tets"]) == 2 and r["tets"][1] == 4 and r["tets"][0] > 1000,
          "python-module: tets is (n, 4) point ids (2000 interior points: n > 1000)", repr(r["tets"]))
    check(r["tags"] == [1, 2, 3, 4, 5, 6], "python-module: BoundaryId tags the cube's 6 faces (1..6)",
          repr(r["tags"]))


def strip_spdx(text):
    return "".join(l for l in text.splitlines(True) if "SPDX-License-Identifier" not in l)


def example_cpp(args):
    """The C++ example: the README's blocks are Examples/app/ as it is; built against an install of the build
    tree, run on the bracket."""
    for name, path in (("cpp-cmake", "CMakeLists.txt"), ("cpp-source", "app.cxx")):
        text = block(args, name)
        actual = strip_spdx(open(os.path.join(args.source, "Examples", "app", path)).read())
        check(text == actual, "%s: the README block is Examples/app/%s as it is" % (name, path),
              "they differ" if text != actual else "")
    text = block(args, "cpp-build")
    d = workdir(args, "cpp")
    # The example's own folder is copied: its build must not write into the source tree.
    os.unlink(os.path.join(d, "Examples"))
    shutil.copytree(os.path.join(args.source, "Examples"), os.path.join(d, "Examples"))
    env = dict(os.environ)
    last = None
    for line in shell_lines(text):
        last = run_sh(line.replace("cmake ", args.cmake + " ", 1) if line.startswith("cmake ") else line, d,
                      timeout=900, env=env)
        if last.returncode != 0:
            return
    m = re.search(r"^(\d+) vertices, (\d+) tetrahedra$", last.stdout, re.MULTILINE)
    check(m is not None and int(m.group(2)) > 5000, "app prints 'N vertices, M tetrahedra' (5000 interior points: "
          "M > 5000)", last.stdout[-200:])
    check_bracket_msh(os.path.join(d, "part.msh"), "app's part.msh")


def example_plugin_path(args):
    """PV_PLUGIN_PATH as the README sets it: pvpython (for the GUI, which a test cannot click) then has the ODT
    filters without LoadPlugin."""
    text = block(args, "plugin-path")
    d = workdir(args, "plugin-path")
    lines = shell_lines(text)
    exports = [l for l in lines if l.startswith("export ")]
    check(len(exports) == 1 and lines[-1].split()[0] == "paraview",
          "plugin-path: an export, then paraview", repr(lines))
    probe = "from paraview.simple import *\nprint('ODTMesher' in dir(), 'ODTSizingField' in dir())\n"
    open(os.path.join(d, "probe.py"), "w").write(probe)
    p = run_sh("%s; %s --force-offscreen-rendering probe.py" % (exports[0], args.pvpython), d)
    check(p.stdout.strip().endswith("True True"), "plugin-path: pvpython loads ODTMesher and ODTSizingField at start",
          repr(p.stdout[-200:]))


EXAMPLES = {
    "cli": example_cli,
    "pvpython-graded": example_pvpython_graded,
    "pvpython-auto-density": example_pvpython_auto_density,
    "python-module": example_python_module,
    "cpp": example_cpp,
    "plugin-path": example_plugin_path,
}
# Blocks checked as part of another example.
PART_OF = {"cpp-cmake": "cpp", "cpp-source": "cpp", "cpp-build": "cpp"}


def check_markers(args):
    blocks = readme_blocks(args.readme)
    check(len(blocks) > 5, "README.md: its code blocks found", "%d" % len(blocks))
    names = []
    for marker, lang, text, line in blocks:
        if not check(marker is not None, "README.md line %d: the ```%s block has a test marker" % (line, lang),
                     text.splitlines()[0] if text.strip() else ""):
            continue
        if marker.startswith("skip:"):
            check(len(marker) > len("skip:") + 3, "README.md line %d: a skipped block says why" % line)
            continue
        names.append(marker)
        check(marker in EXAMPLES or marker in PART_OF, "README.md line %d: test %r has a check" % (line, marker))
    for name in list(EXAMPLES) + list(PART_OF):
        if name not in ("cpp",):
            check(names.count(name) == 1, "README.md has the example %r once" % name, "%d" % names.count(name))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--tmp", required=True)
    ap.add_argument("--only", default="", help="blocks, or one of: " + ", ".join(EXAMPLES))
    ap.add_argument("--pvpython", default=shutil.which("pvpython") or "pvpython")
    ap.add_argument("--cmake", default=shutil.which("cmake") or "cmake")
    args = ap.parse_args()
    args.source = os.path.abspath(args.source)
    args.build = os.path.abspath(args.build)
    args.tmp = os.path.abspath(args.tmp)
    args.readme = os.path.join(args.source, "README.md")
    os.makedirs(args.tmp, exist_ok=True)
    if args.only in ("", "blocks"):
        check_markers(args)
    for name, fn in EXAMPLES.items():
        if args.only in ("", name):
            fn(args)
    return summary()


if __name__ == "__main__":
    sys.exit(main())

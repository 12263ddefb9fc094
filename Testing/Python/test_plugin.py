# SPDX-License-Identifier: BSD-3-Clause
"""Tier 3: the ODTMesher proxy of the ODTMesh ParaView plugin, in pvbatch.

    pvbatch Testing/Python/test_plugin.py --plugin PATH/ODTMesh.so --data DATA_DIR

Loads the plugin, meshes Data/cube_coarse.vtp uniformly and with the paper's
Figure 8 density (Data/cube_fig8_density.vti), and checks the output arrays,
the volume, the point count, gradation, the proxy's properties, that a bad
(open) surface gives an empty output instead of a crash, and determinism; and
the ODTSizingField proxy on Data/thin_thick.vtp feeding ODTMesher (arrays,
grading, the SampleSpacing mode, a refused parameter).
Prints one line per check; exits with status 1 if any check fails.
"""
import argparse
import math
import os
import sys
import traceback

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING

VTK_TETRA = 10
CUBE_COARSE_POINTS = 218  # Data/README.md
CUBE_VOLUME = 8.0

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, failures, summary  # noqa: E402,F401


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="path of ODTMesh.so")
    parser.add_argument("--data", required=True, help="the project's Data directory")
    return parser.parse_args()


def fetch(proxy):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def mesher(surface, points=300, seed=2, iterations=60, density=None):
    m = ODTMesher(Input=surface)
    # Kept-boundary mode: the checks count the input's 218 boundary vertices.
    m.RemeshBoundary = 0
    m.NumberOfInteriorPoints = points
    m.RandomSeed = seed
    m.MaxIterations = iterations
    if density is not None:
        m.Density = density
        m.DensityArray = ["POINTS", "Density"]
    return m


def cell_types(mesh):
    return {mesh.GetCellType(i) for i in range(mesh.GetNumberOfCells())}


def points_of(mesh):
    if mesh.GetPoints() is None:
        return np.zeros((0, 3))
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)


def tets_of(mesh):
    """(n, 4) array of the point ids of the cells (all tetrahedra)."""
    n = mesh.GetNumberOfCells()
    ids = np.empty((n, 4), dtype=np.int64)
    for c in range(n):
        cell_ids = mesh.GetCell(c).GetPointIds()
        for k in range(4):
            ids[c, k] = cell_ids.GetId(k)
    return ids


def unique_edges(tets):
    pairs = np.concatenate([tets[:, [i, j]] for i in range(4) for j in range(i + 1, 4)])
    pairs.sort(axis=1)
    return np.unique(pairs, axis=0)


def field_scalar(mesh, name):
    array = mesh.GetFieldData().GetAbstractArray(name)
    if array is None or array.GetNumberOfTuples() == 0:
        return None
    if hasattr(array, "GetTuple1"):
        return array.GetTuple1(0)
    return array.GetValue(0)


def test_uniform(reader):
    print("--- uniform mesh of cube_coarse.vtp (300 points, seed 2, 60 iterations)")
    m = mesher(reader)
    mesh = fetch(m)
    check(mesh is not None and mesh.IsA("vtkUnstructuredGrid"), "the output is a vtkUnstructuredGrid",
          mesh.GetClassName() if mesh is not None else "None")
    nc = mesh.GetNumberOfCells()
    check(nc > 0, "the output has cells", "%d cells" % nc)
    types = cell_types(mesh)
    check(types == {VTK_TETRA}, "all cells are tetrahedra (VTK_TETRA = 10)", "types %s" % sorted(types))

    cd, pd, fd = mesh.GetCellData(), mesh.GetPointData(), mesh.GetFieldData()
    for name in ("RadiusRatio", "MinDihedralAngle", "MaxDihedralAngle", "Volume"):
        a = cd.GetArray(name)
        check(a is not None and a.GetNumberOfTuples() == nc, "cell array %s present, one value per cell" % name)
    for name in ("Density", "BoundaryPoint"):
        a = pd.GetArray(name)
        check(a is not None and a.GetNumberOfTuples() == mesh.GetNumberOfPoints(),
              "point array %s present, one value per point" % name)
    for name in ("ODTEnergy", "Iterations", "StopReason"):
        check(fd.GetAbstractArray(name) is not None, "field data %s present" % name,
              "value %r" % (field_scalar(mesh, name),))

    if cd.GetArray("Volume") is not None:
        vol = vtk_to_numpy(cd.GetArray("Volume")).astype(np.float64)
        total = float(vol.sum())
        check(abs(total - CUBE_VOLUME) <= 1e-9 * CUBE_VOLUME, "sum of Volume is 8 within 1e-9 relative",
              "sum %.15g, rel. error %.3g" % (total, abs(total - CUBE_VOLUME) / CUBE_VOLUME))
        check(bool(np.all(vol > 0)), "every Volume is positive", "min %.3g" % vol.min())

    steiner = field_scalar(mesh, "SteinerPoints")
    steiner = int(steiner) if steiner is not None else 0
    # QualityImprovement (on by default) may insert and remove free points.
    inserted = int(field_scalar(mesh, "InsertedPoints") or 0)
    removed = int(field_scalar(mesh, "RemovedPoints") or 0)
    expected = CUBE_COARSE_POINTS + 300 + steiner + inserted - removed
    check(mesh.GetNumberOfPoints() == expected,
          "number of points is 218 + 300 + SteinerPoints + InsertedPoints - RemovedPoints",
          "%d points, %d Steiner, %d inserted, %d removed, expected %d"
          % (mesh.GetNumberOfPoints(), steiner, inserted, removed, expected))
    delaunay = field_scalar(mesh, "Delaunay")
    check(delaunay in (0.0, 1.0), "field data Delaunay is 0 or 1", "Delaunay %r" % (delaunay,))

    if m.GetProperty("Optimizer") is not None:
        local = mesher(reader)
        local.Optimizer = "LBFGS"
        lm = fetch(local)
        lit = field_scalar(lm, "Iterations")
        check(lm.GetNumberOfCells() > 0 and lit is not None and 0 <= lit <= 60,
              "Optimizer LBFGS: a mesh, and Iterations within [0, MaxIterations = 60]",
              "%d cells, Iterations %r" % (lm.GetNumberOfCells(), lit))
        Delete(local)

    bp = pd.GetArray("BoundaryPoint")
    if bp is not None:
        nb = int(np.count_nonzero(vtk_to_numpy(bp)))
        check(nb == CUBE_COARSE_POINTS, "218 points are flagged BoundaryPoint", "%d flagged" % nb)
    # MaxIterations bounds the local L-BFGS phase; the global-ODT optimiser
    # (when the proxy has it and selects it) adds its rounds and final run.
    it = field_scalar(mesh, "Iterations")
    bound, how = 60, "MaxIterations = 60"
    if m.GetProperty("Optimizer") is not None and str(m.GetProperty("Optimizer").GetData()) in ("2", "GlobalODT"):
        rounds, per_round = int(m.GetPropertyValue("GlobalRounds")), int(m.GetPropertyValue("IterationsPerRound"))
        final = int(m.GetPropertyValue("FinalIterations"))
        bound += rounds * per_round + final
        how += " + GlobalRounds %d x IterationsPerRound %d + FinalIterations %d" % (rounds, per_round, final)
    check(it is not None and 0 <= it <= bound, "Iterations within [0, %s]" % how,
          "Iterations %r, bound %d" % (it, bound))
    Delete(m)
    return mesh


def test_density(reader, data):
    print("--- graded mesh of cube_coarse.vtp with cube_fig8_density.vti")
    grid = XMLImageDataReader(FileName=[os.path.join(data, "cube_fig8_density.vti")])
    m = mesher(reader, density=grid)
    mesh = fetch(m)
    nc = mesh.GetNumberOfCells()
    check(nc > 0 and cell_types(mesh) == {VTK_TETRA}, "the graded mesh is produced, tetrahedra only", "%d cells" % nc)
    rho_array = mesh.GetPointData().GetArray("Density")
    bp_array = mesh.GetPointData().GetArray("BoundaryPoint")
    if nc == 0 or rho_array is None or bp_array is None:
        check(False, "graded mesh has Density and BoundaryPoint arrays")
        return
    vol = vtk_to_numpy(mesh.GetCellData().GetArray("Volume")).astype(np.float64)
    check(abs(vol.sum() - CUBE_VOLUME) <= 1e-9 * CUBE_VOLUME, "graded mesh volume is 8 within 1e-9 relative",
          "sum %.15g" % vol.sum())
    rho = vtk_to_numpy(rho_array).astype(np.float64)
    boundary = vtk_to_numpy(bp_array) != 0
    check(float(rho.max()) > 0.3, "some points have Density > 0.3", "max Density %.3g" % rho.max())

    pts = points_of(mesh)
    edges = unique_edges(tets_of(mesh))
    length = np.linalg.norm(pts[edges[:, 0]] - pts[edges[:, 1]], axis=1)
    centre = (rho[edges[:, 0]] > 0.3) & (rho[edges[:, 1]] > 0.3)
    near_boundary = boundary[edges[:, 0]] | boundary[edges[:, 1]]
    if not check(centre.any() and near_boundary.any(), "there are centre edges (both ends Density > 0.3) and "
                 "boundary edges (an end on the surface)", "%d centre, %d boundary" % (centre.sum(), near_boundary.sum())):
        return
    h_centre, h_boundary = float(length[centre].mean()), float(length[near_boundary].mean())
    check(h_centre < h_boundary, "mean edge length near the centre < near the boundary",
          "centre %.4f, boundary %.4f, ratio %.3f" % (h_centre, h_boundary, h_centre / h_boundary))
    Delete(m)


def density_range(mesh):
    a = mesh.GetPointData().GetArray("Density")
    return tuple(a.GetRange()) if a is not None else None


def errors_of(proxy):
    """Records the VTK error messages of the proxy's filter (pvbatch: same process)."""
    errors = []
    algorithm = proxy.GetClientSideObject()

    @calldata_type(VTK_STRING)
    def on_error(obj, event, calldata):
        errors.append(str(calldata))
    algorithm.AddObserver("ErrorEvent", on_error)
    return errors


def expect_unknown_array(proxy, what):
    """DensityArray names an array the grid does not have: an error naming it, an empty output."""
    proxy.DensityArray = ["POINTS", "NoSuchArray"]
    errors = errors_of(proxy)
    out = fetch(proxy)
    text = " ".join(" | ".join(errors).split())
    check(out.GetNumberOfPoints() == 0 and "no point array 'NoSuchArray'" in text,
          "%s, DensityArray NoSuchArray: an error naming the array and an empty output" % what,
          "%d points; %s" % (out.GetNumberOfPoints(), text[-160:]))
    Delete(proxy)


def test_density_array(reader, data):
    print("--- the Density Array choice is honoured: a grid whose active scalars are not the density")
    fig8 = XMLImageDataReader(FileName=[os.path.join(data, "cube_fig8_density.vti")])
    # Each Calculator's result becomes the active scalars: Graded = exp(2x)
    # (graded on the surface too), then a Flat array, the active one.
    graded = Calculator(Input=fig8)
    graded.ResultArrayName = "Graded"
    graded.Function = "exp(2*coordsX)"
    grid = Calculator(Input=graded)
    grid.ResultArrayName = "Flat"
    grid.Function = "1 + 0*Graded"
    image = fetch(grid)
    active = image.GetPointData().GetScalars()
    check(active is not None and active.GetName() == "Flat" and image.GetPointData().GetArray("Graded") is not None,
          "the grid has Graded and the active scalars Flat", active.GetName() if active is not None else "none")
    ranges = {}
    for name in ("Graded", "Flat"):
        m = mesher(reader, points=150, iterations=10, density=grid)
        m.DensityArray = ["POINTS", name]
        mesh = fetch(m)
        ranges[name] = density_range(mesh)
        check(mesh.GetNumberOfCells() > 0, "DensityArray %s: a mesh" % name, "%d cells" % mesh.GetNumberOfCells())
        Delete(m)
    g, flat = ranges["Graded"], ranges["Flat"]
    check(g is not None and g[1] > 10 * g[0], "DensityArray Graded (not the active scalars): the mesh's Density is "
          "exp(2x), max/min > 10", "range %s" % (g,))
    check(flat is not None and abs(flat[0] - 1) < 1e-9 and abs(flat[1] - 1) < 1e-9,
          "DensityArray Flat: the mesh's Density is 1 everywhere (1e-9)", "range %s" % (flat,))

    # A density input that has not run when the mesher is made: ParaView
    # leaves the choice at its placeholder, which means the active scalars.
    fresh = Calculator(Input=Calculator(Input=fig8, ResultArrayName="Graded", Function="exp(2*coordsX)"),
                       ResultArrayName="Flat", Function="1 + 0*Graded")
    m = ODTMesher(Input=reader, Density=fresh)
    m.RemeshBoundary = 0
    m.NumberOfInteriorPoints = 150
    m.MaxIterations = 10
    unset = list(m.DensityArray)
    mesh = fetch(m)
    r = density_range(mesh)
    check(mesh.GetNumberOfCells() > 0 and r is not None and abs(r[0] - 1) < 1e-9 and abs(r[1] - 1) < 1e-9,
          "no choice made (ParaView's placeholder %r): the active scalars Flat are used" % (unset,),
          "%d cells, Density range %s" % (mesh.GetNumberOfCells(), r))
    Delete(m)

    expect_unknown_array(mesher(reader, points=150, iterations=10, density=grid), "ODTMesher")

    mean_x = {}
    for name in ("Graded", "Flat"):
        r = ODTSurfaceRemesher(Input=reader, Density=grid)
        r.NumberOfSurfacePoints = 600
        r.DensityArray = ["POINTS", name]
        mean_x[name] = float(np.mean(points_of(fetch(r))[:, 0]))
        Delete(r)
    # exp(2x) puts more vertices at large x; the flat density spreads them
    # evenly (mean x about 0).
    check(mean_x["Graded"] > mean_x["Flat"] + 0.1,
          "ODTSurfaceRemesher: DensityArray Graded moves the vertices to large x, Flat does not (mean x > +0.1)",
          "mean x: Graded %.3f, Flat %.3f" % (mean_x["Graded"], mean_x["Flat"]))
    expect_unknown_array(ODTSurfaceRemesher(Input=reader, Density=grid), "ODTSurfaceRemesher")
    Delete(grid)
    Delete(graded)


def test_properties(reader):
    print("--- the proxy's properties")
    m = ODTMesher(Input=reader)
    values = {
        "NumberOfInteriorPoints": 123,
        "MaxIterations": 17,
        "GradientTolerance": 0.005,
        "RandomSeed": 9,
        "DensityArray": ["POINTS", "Density"],
        "DensityFloor": 1e-4,
        "LBFGSMemory": 5,
    }
    # Properties added to the proxy since the brief was written: checked
    # only when they exist.
    optional = {
        "Optimizer": "LBFGS",
        "GlobalRounds": 3,
        "IterationsPerRound": 4,
        "FinalIterations": 6,
        "PerturbationScale": 0.1,
        "Temperature": 1e-6,
        "CoolingFactor": 0.8,
        "QualityImprovement": 0,
        "MinimumDihedralTarget": 25.0,
        "MaximumDihedralTarget": 140.0,
        "ImprovementPasses": 3,
        "BoundaryVertexSliding": 0,
    }
    for name in list(optional):
        if m.GetProperty(name) is None:
            del optional[name]
    print("    (also present: %s)" % (", ".join(optional) or "none"))
    for name, value in list(values.items()) + list(optional.items()):
        prop = m.GetProperty(name)
        if not check(prop is not None, "property %s exists" % name):
            continue
        try:
            m.SetPropertyWithName(name, value)
            got = m.GetPropertyValue(name)
            if isinstance(value, list):
                ok = [str(v) for v in got][-len(value):] == value or list(got)[:] == value
                got_s = list(got)
            elif isinstance(value, float):
                ok = math.isclose(float(got), value, rel_tol=1e-12)
                got_s = got
            elif isinstance(value, str):
                got = got.GetData() if hasattr(got, "GetData") else got
                ok = str(got) == value
                got_s = got
            else:
                ok = int(got) == value
                got_s = got
            check(ok, "property %s is settable" % name, "set %r, read %r" % (value, got_s))
        except Exception as e:  # noqa: BLE001
            check(False, "property %s is settable" % name, repr(e))
    # Issue 12: the boundary is remeshed by default; absolute sizes are off.
    for name, default in (("RemeshBoundary", 1), ("TargetEdgeLength", 0.0), ("MaximumEdgeLength", 0.0)):
        fresh = ODTMesher(Input=reader)
        prop = fresh.GetProperty(name)
        check(prop is not None and float(fresh.GetPropertyValue(name)) == default,
              "property %s exists with default %g" % (name, default),
              "%r" % (fresh.GetPropertyValue(name) if prop is not None else None))
        Delete(fresh)
    # Input and Density are input properties.
    for name in ("Input", "Density"):
        check(m.GetProperty(name) is not None, "input property %s exists" % name)

    label = None
    try:
        label = m.SMProxy.GetXMLLabel()
    except Exception:  # noqa: BLE001
        pass
    if label is None:
        print("[SKIP] the proxy's label (XMLLabel not available)")
    else:
        check(label == "ODT Mesher", "the proxy's label is 'ODT Mesher'", "label %r" % label)
    try:
        menu = None
        hints = m.SMProxy.GetHints()
        if hints is not None:
            for i in range(hints.GetNumberOfNestedElements()):
                e = hints.GetNestedElement(i)
                if e.GetName() == "ShowInMenu":
                    menu = e.GetAttribute("category")
        check(menu == "Mesh Generation", "the proxy shows in the 'Mesh Generation' filters category",
              "category %r" % menu)
    except Exception as e:  # noqa: BLE001
        print("[SKIP] the proxy's menu category (%r)" % e)
    Delete(m)


def test_bad_input(reader):
    print("--- bad input: an open surface (a clipped sphere) must give an empty output, not a crash")
    sphere = Sphere(ThetaResolution=16, PhiResolution=16)
    clip = Clip(Input=sphere)
    clip.ClipType = "Plane"
    # Off the sphere's vertices, so that the cut makes no zero-area pieces.
    clip.ClipType.Origin = [0.05, 0.0, 0.0]
    clip.ClipType.Normal = [1.0, 0.0, 0.0]
    surface = ExtractSurface(Input=clip)
    surface.UpdatePipeline()
    info = surface.GetDataInformation()
    check(info.GetNumberOfCells() > 0, "the clipped sphere surface is not empty", "%d cells" % info.GetNumberOfCells())
    # SurfaceRepair Off: the refusal (issue 26 made Auto the default, which
    # repairs this surface: checked after the refusal).
    m = mesher(surface, points=50, iterations=10)
    m.SurfaceRepair = "Off"
    # In pvbatch (built-in session) the VTK filter is in this process: catch
    # its error message to check the reason given.
    errors = []
    algorithm = m.GetClientSideObject()
    if algorithm is not None:
        @calldata_type(VTK_STRING)
        def on_error(obj, event, calldata):
            errors.append(str(calldata))
        algorithm.AddObserver("ErrorEvent", on_error)
    try:
        mesh = fetch(m)
        check(mesh.GetNumberOfCells() == 0 and mesh.GetNumberOfPoints() == 0,
              "the open surface gives 0 cells (and 0 points)",
              "%d cells, %d points" % (mesh.GetNumberOfCells(), mesh.GetNumberOfPoints()))
    except Exception as e:  # noqa: BLE001
        check(False, "the open surface gives 0 cells without an exception", repr(e))
    if algorithm is not None:
        text = " | ".join(errors)
        check("open surface" in text, "the filter's error names the open surface", " ".join(text.split())[-120:])
    Delete(m)
    print("--- the same open surface with SurfaceRepair Auto (the default): its hole filled, then meshed")
    m = mesher(surface, points=50, iterations=10)
    warnings = []
    algorithm = m.GetClientSideObject()
    if algorithm is not None:
        @calldata_type(VTK_STRING)
        def on_warning(obj, event, calldata):
            warnings.append(str(calldata))
        algorithm.AddObserver("WarningEvent", on_warning)
    mesh = fetch(m)
    holes = mesh.GetFieldData().GetArray("HolesFilled")
    check(mesh.GetNumberOfCells() > 0, "Auto: the open surface is repaired and meshed",
          "%d cells" % mesh.GetNumberOfCells())
    check(holes is not None and holes.GetTuple1(0) >= 1, "Auto: field data HolesFilled >= 1",
          repr(holes.GetTuple1(0) if holes is not None else None))
    if algorithm is not None:
        text = " | ".join(warnings)
        check("repaired" in text, "Auto: a warning says the surface was repaired", " ".join(text.split())[-160:])
    Delete(m)
    # The filter must still work after a failure.
    m = mesher(reader, points=50, iterations=10)
    mesh = fetch(m)
    check(mesh.GetNumberOfCells() > 0, "a good surface meshes again after the failure",
          "%d cells" % mesh.GetNumberOfCells())
    Delete(m)


def proxy_label_and_menu(proxy):
    label = menu = None
    try:
        label = proxy.SMProxy.GetXMLLabel()
        hints = proxy.SMProxy.GetHints()
        if hints is not None:
            for i in range(hints.GetNumberOfNestedElements()):
                e = hints.GetNestedElement(i)
                if e.GetName() == "ShowInMenu":
                    menu = e.GetAttribute("category")
    except Exception:  # noqa: BLE001
        pass
    return label, menu


def test_sizing_field(data):
    print("--- ODTSizingField on thin_thick.vtp, feeding ODTMesher's Density input")
    surface = XMLPolyDataReader(FileName=[os.path.join(data, "thin_thick.vtp")])
    sizing = ODTSizingField(Input=surface)
    label, menu = proxy_label_and_menu(sizing)
    check(label == "ODT Sizing Field", "the proxy's label is 'ODT Sizing Field'", "label %r" % label)
    check(menu == "Mesh Generation", "ODTSizingField shows in the 'Mesh Generation' category", "category %r" % menu)
    for name, value in (("FeatureScale", 1.0), ("Gradation", 0.4), ("MinimumSize", 0.0), ("MaximumSize", 0.0),
                        ("SampleSpacing", 0.0), ("SurfaceSampleSpacing", 0.0), ("Margin", 0.05)):
        prop = sizing.GetProperty(name)
        check(prop is not None and math.isclose(float(sizing.GetPropertyValue(name)), value),
              "property %s exists with default %g" % (name, value))
    check(list(sizing.Dimensions) == [64, 64, 64], "property Dimensions defaults to 64 64 64")
    sizing.Dimensions = [48, 32, 32]
    image = fetch(sizing)
    check(image is not None and image.IsA("vtkImageData") and list(image.GetDimensions()) == [48, 32, 32],
          "the output is a 48 x 32 x 32 vtkImageData",
          "%s" % (list(image.GetDimensions()) if image is not None else None))
    pd = image.GetPointData()
    for name in ("Sizing", "Density", "SurfaceDensity", "LocalFeatureSize"):
        a = pd.GetArray(name)
        check(a is not None and a.GetNumberOfTuples() == image.GetNumberOfPoints(), "point array %s" % name)
    scalars = pd.GetScalars()
    check(scalars is not None and scalars.GetName() == "Density", "Density is the active scalars")
    if pd.GetArray("Sizing") is not None:
        mu = vtk_to_numpy(pd.GetArray("Sizing"))
        rho = vtk_to_numpy(pd.GetArray("Density"))
        check(abs(rho.max() - 1.0) < 1e-12 and mu.max() > 3 * mu.min(), "Density has maximum 1, Sizing is graded",
              "sizing %.4g .. %.4g" % (mu.min(), mu.max()))
        b = image.GetBounds()
        check(b[0] < -1 and b[1] > 2.6 and b[2] < -1 and b[3] > 1 and b[4] < -1 and b[5] > 1,
              "the grid covers the surface's bounding box", "%s" % (b,))

    m = ODTMesher(Input=surface, Density=sizing)
    m.NumberOfInteriorPoints = 600
    m.Optimizer = "LBFGS"
    m.MaxIterations = 20
    m.RandomSeed = 1
    mesh = fetch(m)
    nc = mesh.GetNumberOfCells()
    check(nc > 0 and cell_types(mesh) == {VTK_TETRA}, "ODTSizingField -> ODTMesher gives a tetrahedral mesh",
          "%d cells" % nc)
    if nc:
        # Without a Density Array choice the mesher reads the active scalars,
        # the sizing field's Density (1/mu^5, max 1, down to ~1e-3 here), not
        # Sizing (mu, 0.05 .. 0.5).
        rho = vtk_to_numpy(mesh.GetPointData().GetArray("Density"))
        check(rho.max() > 0.6 and rho.min() < 0.01, "the mesher used the sizing field's Density array by default",
              "mesh Density %.3g .. %.3g" % (rho.min(), rho.max()))
        pts = points_of(mesh)
        tets = tets_of(mesh)
        centre = pts[tets].mean(axis=1)
        length = np.stack([np.linalg.norm(pts[tets[:, i]] - pts[tets[:, j]], axis=1)
                           for i in range(4) for j in range(i + 1, 4)], axis=1).mean(axis=1)
        fin = centre[:, 0] > 1.1
        core = np.all(np.abs(centre) < 0.7, axis=1)
        if check(fin.any() and core.any(), "tets in the fin and in the block's core"):
            ratio = float(length[core].mean() / length[fin].mean())
            check(ratio > 1.8, "mean tet edge length in the block's core > 1.8 x in the fin", "ratio %.3f" % ratio)

    print("--- ODTSizingField with SampleSpacing 0.1 (extent from the input bounds)")
    sizing.SampleSpacing = 0.1
    m.UpdatePipeline()
    image = fetch(sizing)
    dims = list(image.GetDimensions())
    # bounds 3.6 x 2 x 2 plus 2 x 0.05 x 3.6 margin: 3.96 / 0.1 -> 41 points, 2.36 / 0.1 -> 25 points
    check(dims == [41, 25, 25] and abs(image.GetSpacing()[0] - 0.1) < 1e-15, "41 x 25 x 25 points at spacing 0.1",
          "%s" % dims)
    info = sizing.GetDataInformation()
    check(info.GetNumberOfPoints() == 41 * 25 * 25, "ParaView's data information has 41 x 25 x 25 points",
          "%d" % info.GetNumberOfPoints())
    mesh = fetch(m)
    check(mesh.GetNumberOfCells() > 0, "the mesher meshes from the SampleSpacing field", "%d cells" % mesh.GetNumberOfCells())

    print("--- ODTSizingField: MinimumSize > MaximumSize gives an empty output, not a crash")
    bad = ODTSizingField(Input=surface)
    bad.Dimensions = [16, 16, 16]
    bad.MinimumSize = 0.5
    bad.MaximumSize = 0.1
    errors = []
    algorithm = bad.GetClientSideObject()
    if algorithm is not None:
        @calldata_type(VTK_STRING)
        def on_error(obj, event, calldata):
            errors.append(str(calldata))
        algorithm.AddObserver("ErrorEvent", on_error)
    out = fetch(bad)
    check(out.GetNumberOfPoints() == 0, "empty output", "%d points" % out.GetNumberOfPoints())
    if algorithm is not None:
        check(any("larger than MaximumSize" in e for e in errors), "the error says MinimumSize is larger",
              " ".join(" | ".join(errors).split())[-150:])
    Delete(bad)
    Delete(m)
    Delete(sizing)


def test_determinism(reader, first):
    print("--- determinism: the same RandomSeed gives the same points, another seed other points")
    a = points_of(first)
    m2 = mesher(reader, seed=2)
    b = points_of(fetch(m2))
    m3 = mesher(reader, seed=3)
    c = points_of(fetch(m3))
    check(a.shape == b.shape and np.array_equal(a, b), "RandomSeed 2 twice: identical point coordinates",
          "%s vs %s points" % (a.shape[0], b.shape[0]))
    differs = a.shape != c.shape or not np.array_equal(a, c)
    check(differs, "RandomSeed 2 vs 3: different point coordinates")
    if a.shape == c.shape:
        check(np.array_equal(a[:CUBE_COARSE_POINTS], c[:CUBE_COARSE_POINTS]),
              "the 218 surface points are the same (and first) for both seeds")
    Delete(m3)
    Delete(m2)


def main():
    args = parse_args()
    print("--- loading plugin %s" % args.plugin)
    try:
        LoadPlugin(args.plugin, remote=False, ns=globals())
    except Exception as e:  # noqa: BLE001
        check(False, "the plugin loads", repr(e))
        return 1
    check("ODTMesher" in globals(), "the plugin defines ODTMesher in paraview.simple")
    if failures():
        return 1

    reader = XMLPolyDataReader(FileName=[os.path.join(args.data, "cube_coarse.vtp")])
    reader.UpdatePipeline()
    check(reader.GetDataInformation().GetNumberOfPoints() == CUBE_COARSE_POINTS,
          "cube_coarse.vtp reads with 218 points")

    tests = [
        ("uniform", lambda: test_uniform(reader)),
        ("density", lambda: test_density(reader, args.data)),
        ("properties", lambda: test_properties(reader)),
        ("density array", lambda: test_density_array(reader, args.data)),
        ("bad input", lambda: test_bad_input(reader)),
        ("sizing field", lambda: test_sizing_field(args.data)),
    ]
    first = None
    for name, fn in tests:
        try:
            result = fn()
            if name == "uniform":
                first = result
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "%s checks ran without a Python exception" % name)
    if first is not None:
        try:
            test_determinism(reader, first)
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "determinism checks ran without a Python exception")

    return summary()


if __name__ == "__main__":
    sys.exit(main())

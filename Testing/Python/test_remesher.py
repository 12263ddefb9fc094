# SPDX-License-Identifier: BSD-3-Clause
"""Tier 3: the ODTSurfaceRemesher proxy and ODTMesher's RemeshBoundary, in pvbatch.

    pvbatch Testing/Python/test_remesher.py --plugin PATH/ODTMesh.so --data DATA_DIR

Remeshes the CAD-style cylinder of Data/ (long thin triangles, sliver fans)
and the coarse cube, checks the output's quality arrays, that the cube's
corners survive, that a bad input gives an empty output, and that the mesher
with RemeshBoundary gives a tet mesh whose boundary is the remeshed surface.
Prints one line per check; exits with status 1 if any check fails.
"""
import os
import sys
import traceback

# The check/fetch helpers of the plugin test (same directory, same rules).
from test_plugin import check, failures, fetch, field_scalar, parse_args, summary
from paraview.simple import *  # noqa: F401,F403

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy


def test_cylinder(data):
    raw = XMLPolyDataReader(FileName=[os.path.join(data, "cad_cylinder.vtp")])
    remesher = ODTSurfaceRemesher(Input=raw)
    remesher.NumberOfSurfacePoints = 1500
    out = fetch(remesher)
    n = out.GetNumberOfPoints()
    check(out.IsA("vtkPolyData") and out.GetNumberOfPolys() > 0, "the remesher outputs triangles",
          "%d points, %d triangles" % (n, out.GetNumberOfPolys()))
    check(abs(n - 1500) <= 150, "NumberOfSurfacePoints 1500 is met within 10%", "%d" % n)
    before = field_scalar(out, "InputMinTriangleAngle")
    after = field_scalar(out, "MinTriangleAngle")
    check(before is not None and after is not None and before < 5.0 and after >= 30.0,
          "minimum triangle angle: input below 5 degrees, output at least 30",
          "%.2f -> %.2f" % (before or -1, after or -1))
    angles = vtk_to_numpy(out.GetCellData().GetArray("MinAngle"))
    check(abs(float(angles.min()) - after) < 1e-9, "the MinAngle cell array agrees with MinTriangleAngle")
    check(field_scalar(out, "FeatureCurves") == 2, "the two rims are found as feature curves")


def test_cube_corners(data):
    cube = XMLPolyDataReader(FileName=[os.path.join(data, "cube_coarse.vtp")])
    remesher = ODTSurfaceRemesher(Input=cube)
    remesher.NumberOfSurfacePoints = 800
    remesher.FeatureAngle = 60
    out = fetch(remesher)
    pts = vtk_to_numpy(out.GetPoints().GetData())
    corners = int(np.sum(np.all(np.abs(pts) == 1.0, axis=1)))
    check(corners == 8, "the cube's 8 corners are output vertices exactly", "%d" % corners)
    feature = vtk_to_numpy(out.GetPointData().GetArray("FeatureType"))
    check(int(np.sum(feature == 2)) == 8, "FeatureType marks 8 corners")

    # TargetEdgeLength instead of a count: edges within the split/collapse band.
    remesher.TargetEdgeLength = 0.2
    out = fetch(remesher)
    pts = vtk_to_numpy(out.GetPoints().GetData())
    tris = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.linalg.norm(pts[tris] - pts[np.roll(tris, 1, axis=1)], axis=2).ravel()
    check(0.8 * 0.2 <= float(np.median(edges)) <= 1.2 * 0.2,
          "TargetEdgeLength 0.2: the median edge length is within 20% of it", "median %.4f" % np.median(edges))
    check(abs(field_scalar(out, "TargetEdgeLength") - 0.2) < 1e-12, "the TargetEdgeLength field value is 0.2")


def test_bad_input(data):
    cube = XMLPolyDataReader(FileName=[os.path.join(data, "cube_coarse.vtp")])
    clip = Clip(Input=cube)  # an open surface
    clip.ClipType = "Plane"
    clip.ClipType.Normal = [1, 0, 0]
    surface = ExtractSurface(Input=clip)
    # SurfaceRepair Off refuses it (Auto, the default since issue 26, fills the hole).
    remesher = ODTSurfaceRemesher(Input=surface)
    remesher.SurfaceRepair = "Off"
    out = fetch(remesher)
    check(out.GetNumberOfPoints() == 0, "SurfaceRepair Off: an open surface gives an empty output (no crash)")
    repaired = ODTSurfaceRemesher(Input=surface)
    out = fetch(repaired)
    holes = out.GetFieldData().GetArray("HolesFilled")
    check(out.GetNumberOfPolys() > 0 and holes is not None and holes.GetTuple1(0) >= 1,
          "SurfaceRepair Auto: the open surface is repaired (HolesFilled >= 1) and remeshed",
          "%d triangles" % out.GetNumberOfPolys())
    remesher2 = ODTSurfaceRemesher(Input=cube)
    check(fetch(remesher2).GetNumberOfPolys() > 0, "a good surface remeshes after the failure")


def test_mesher_remesh_boundary(data):
    raw = XMLPolyDataReader(FileName=[os.path.join(data, "cad_cylinder.vtp")])
    m = ODTMesher(Input=raw)
    m.NumberOfInteriorPoints = 800
    m.Optimizer = "LBFGS"
    m.MaxIterations = 40
    m.RemeshBoundary = 1
    m.NumberOfSurfacePoints = 900
    mesh = fetch(m)
    check(mesh.GetNumberOfCells() > 0, "ODTMesher with RemeshBoundary gives a tet mesh", "%d tets" % mesh.GetNumberOfCells())
    boundary = vtk_to_numpy(mesh.GetPointData().GetArray("BoundaryPoint"))
    nb = int(boundary.sum())
    check(abs(nb - 900) <= 90, "its boundary has the requested 900 vertices within 10%", "%d" % nb)
    volume = vtk_to_numpy(mesh.GetCellData().GetArray("Volume"))
    check(float(volume.min()) > 0.0, "every tet has positive volume")


def main():
    args = parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    check("ODTSurfaceRemesher" in globals(), "the plugin defines ODTSurfaceRemesher in paraview.simple")
    if failures():
        return 1
    for name, fn in (("cylinder", test_cylinder), ("cube corners", test_cube_corners),
                     ("bad input", test_bad_input), ("mesher", test_mesher_remesh_boundary)):
        try:
            fn(args.data)
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "%s checks ran without a Python exception" % name)
    return summary()


if __name__ == "__main__":
    sys.exit(main())

# SPDX-License-Identifier: BSD-3-Clause
"""Tier 3: the ODTMeshOptimizer proxy in pvbatch.

    pvbatch Testing/Python/test_optimizer_plugin.py --plugin PATH/ODTMesh.so --data DATA_DIR

The project's own mesher makes a poorly optimised mesh of the coarse cube
(5 L-BFGS iterations, no sliver perturbation or improvement), the "ODT Mesh
Optimizer" (category Mesh Generation) improves it: the output has tets, the
mean radius ratio and the smallest dihedral angle go up from the input's
(field data InputMeanRadiusRatio, InputMinDihedralAngle), the boundary
vertices stay, the volume is kept; with the Figure 8 density grid on port 1
(DensityArray) the Density point array follows the grid; a Tetrahedralize'd
image (hexahedra split into tets) is accepted, the image itself is not a
vtkUnstructuredGrid input. Prints one line per check; exits with status 1 if
any check fails.
"""
import os
import sys
import traceback

from test_plugin import check, failures, fetch, field_scalar, parse_args, proxy_label_and_menu, summary
from paraview.simple import *  # noqa: F401,F403

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy


def rough_mesh(data):
    cube = XMLPolyDataReader(FileName=[os.path.join(data, "cube_coarse.vtp")])
    m = ODTMesher(Input=cube)
    m.NumberOfInteriorPoints = 400
    m.Optimizer = "LBFGS"
    m.MaxIterations = 5
    m.SliverPerturbation = 0
    m.QualityImprovement = 0
    return m


def test_optimize(data):
    rough = rough_mesh(data)
    before = fetch(rough)
    opt = ODTMeshOptimizer(Input=rough)
    opt.Optimizer = "LBFGS"
    out = fetch(opt)
    check(out.GetNumberOfCells() > 0, "the optimizer outputs tets", "%d tets" % out.GetNumberOfCells())
    r0, r1 = field_scalar(out, "InputMeanRadiusRatio"), field_scalar(out, "MeanRadiusRatio")
    d0, d1 = field_scalar(out, "InputMinDihedralAngle"), field_scalar(out, "MinDihedralAngle")
    check(r0 is not None and abs(r0 - field_scalar(before, "MeanRadiusRatio")) < 1e-12,
          "InputMeanRadiusRatio is the input's MeanRadiusRatio", "%s" % r0)
    check(r1 > r0 and d1 > d0, "the mean radius ratio and the smallest dihedral angle go up",
          "%.4f -> %.4f, %.2f -> %.2f" % (r0, r1, d0, d1))
    volume = vtk_to_numpy(out.GetCellData().GetArray("Volume"))
    check(float(volume.min()) > 0.0 and abs(float(volume.sum()) - 8.0) < 1e-12,
          "positive volumes, total 8 (1e-12)", "%.15f" % volume.sum())
    pin = vtk_to_numpy(before.GetPoints().GetData())
    nb = int(vtk_to_numpy(before.GetPointData().GetArray("BoundaryPoint")).sum())
    pout = vtk_to_numpy(out.GetPoints().GetData())
    kept = {tuple(p) for p in pin[:nb]} <= {tuple(p) for p in pout}
    check(kept, "the input's boundary vertices are output vertices, unmoved")
    check(out.GetPointData().GetArray("BoundaryPoint") is not None and out.GetCellData().GetArray("RadiusRatio")
          is not None, "the mesher's arrays are there")
    label, menu = proxy_label_and_menu(opt)
    check(label == "ODT Mesh Optimizer" and menu == "Mesh Generation",
          "the proxy is 'ODT Mesh Optimizer' in Mesh Generation", "%s / %s" % (label, menu))


def test_density(data):
    rough = rough_mesh(data)
    grid = XMLImageDataReader(FileName=[os.path.join(data, "cube_fig8_density.vti")])
    opt = ODTMeshOptimizer(Input=rough, Density=grid)
    opt.DensityArray = ["POINTS", grid.PointData.keys()[0]]
    opt.Optimizer = "LBFGS"
    opt.QualityImprovement = 0
    out = fetch(opt)
    density = vtk_to_numpy(out.GetPointData().GetArray("Density"))
    check(out.GetNumberOfCells() > 0 and float(density.max()) > 2.0 * float(density.min()),
          "with the Figure 8 density grid the Density array varies (max > 2 min)",
          "%.3g .. %.3g" % (density.min(), density.max()))


def test_other_cells(data):
    wavelet = Wavelet(WholeExtent=[0, 3, 0, 3, 0, 3])
    tets = Tetrahedralize(Input=wavelet)
    out = fetch(ODTMeshOptimizer(Input=tets))
    check(out.GetNumberOfCells() > 0, "a Tetrahedralize'd image grid is optimised",
          "%d tets" % out.GetNumberOfCells())
    carried = out.GetPointData().GetArray("RTData")
    check(carried is not None, "its point array RTData is carried over")


def main():
    args = parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    check("ODTMeshOptimizer" in globals(), "the plugin defines ODTMeshOptimizer in paraview.simple")
    if failures():
        return 1
    for name, fn in (("optimize", test_optimize), ("density", test_density), ("other cells", test_other_cells)):
        try:
            fn(args.data)
        except Exception:  # noqa: BLE001
            traceback.print_exc()
            check(False, "%s checks ran without a Python exception" % name)
    return summary()


if __name__ == "__main__":
    sys.exit(main())

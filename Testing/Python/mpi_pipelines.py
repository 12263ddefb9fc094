# SPDX-License-Identifier: BSD-3-Clause
"""The pipelines of pv.mpi, run by pvbatch alone or under mpiexec.

    [mpiexec -n N] pvbatch [--mpi] Testing/Python/mpi_pipelines.py --plugin ODTMesh.so --data DATA --out DIR

Runs ODTMesher (reader surface + split density grid), ODTSurfaceRemesher,
ODTSizingField, ODTSizingField -> ODTMesher, and RedistributeDataSet ->
ExtractSurface -> ODTMesher, fetches each result to the client (rank 0) and
writes it into DIR (inline binary VTK XML); the number of ranks goes to
DIR/ranks.txt. test_mpi.py compares the runs.
"""
import argparse
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--out", required=True)
args = parser.parse_args()
os.makedirs(args.out, exist_ok=True)
LoadPlugin(args.plugin, remote=False, ns=globals())

pm = servermanager.vtkProcessModule.GetProcessModule()
with open(os.path.join(args.out, "ranks.txt"), "w") as f:
    f.write("%d\n" % pm.GetNumberOfLocalPartitions())


def save(proxy, name, port=0):
    data = servermanager.Fetch(proxy, idx=port)
    if data.IsA("vtkImageData"):
        w = vtkXMLImageDataWriter()
    elif data.IsA("vtkPolyData"):
        w = vtkXMLPolyDataWriter()
    else:
        w = vtkXMLUnstructuredGridWriter()
    w.SetInputData(data)
    w.SetDataModeToBinary()
    w.SetFileName(os.path.join(args.out, name))
    w.Write()
    print("wrote %s: %d points, %d cells" % (name, data.GetNumberOfPoints(), data.GetNumberOfCells()), flush=True)


def mesher(surface, density=None, **kw):
    m = ODTMesher(Input=surface, Density=density) if density else ODTMesher(Input=surface)
    m.NumberOfInteriorPoints = 150
    m.Optimizer = "LBFGS"
    m.MaxIterations = 5
    m.RandomSeed = 2
    # 5 iterations on 150 points leave a rough mesh, on which the improvement
    # would lower the mean radius ratio and be put back with a warning; this
    # test is about the ranks, not the improvement.
    m.QualityImprovement = 0
    for k, v in kw.items():
        setattr(m, k, v)
    return m


surface = XMLPolyDataReader(FileName=[os.path.join(args.data, "cube_coarse.vtp")])
grid = XMLImageDataReader(FileName=[os.path.join(args.data, "cube_fig8_density.vti")])

m = mesher(surface, grid)
m.DensityArray = ["POINTS", "Density"]
save(m, "mesher.vtu")
save(m, "mesher_boundary.vtp", port=2)

remesher = ODTSurfaceRemesher(Input=surface, Density=grid)
remesher.NumberOfSurfacePoints = 300
save(remesher, "remesher.vtp")

sizing = ODTSizingField(Input=surface)
sizing.Dimensions = [20, 20, 20]
save(sizing, "sizing.vti")
save(mesher(surface, sizing), "sized_mesher.vtu")

# A surface spread over the ranks (each rank holds part of the triangles);
# the input triangles kept, so that the output's boundary shows whether every
# rank's piece reached the mesher.
spread = ExtractSurface(Input=RedistributeDataSet(Input=surface))
save(mesher(spread, RemeshBoundary=0), "redistributed_mesher.vtu")

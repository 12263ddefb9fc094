#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The Python package odtmesh (vtk_module_wrap_python), without the plugin.

    PYTHONPATH=BUILD/lib/python3.X/dist-packages INTERPRETER Testing/Python/test_python_module.py
        --data DATA_DIR --tmp DIR

INTERPRETER is Debian's /usr/bin/python3 (ParaView's vtkmodules), pvpython or
pvbatch. Checks that `import odtmesh` works and loads no ParaView plugin, that
the wrapped classes have their own setters (vtkODTMesher.SetBoundaryIdArray,
...), meshes Data/cube_coarse.vtp through vtkODTMesher (all three outputs),
and writes it with vtkODTMeshWriter with two volume groups (a RegionId cell
array: x < 0 and x >= 0): the .msh read back (by meshio, when this Python
has it) has two tetrahedron groups and the Boundary output's tags; the
writer refuses an unknown extension with a clear error. Prints one line per
check; exits with status 1 if any fails.
"""
import argparse
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from odt_test_support import check, summary  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--tmp", required=True)
    args = parser.parse_args()
    tmp = os.path.abspath(args.tmp)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    print("Python %s (%s)" % (sys.version.split()[0], sys.executable))

    import odtmesh
    from vtkmodules.vtkCommonCore import vtkIntArray
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    check(all(hasattr(odtmesh, c) for c in ("vtkODTMesher", "vtkODTSizingField", "vtkODTSurfaceRemesher",
                                            "vtkODTMeshWriter")),
          "import odtmesh: the four classes", odtmesh.__file__)
    if "paraview.simple" in sys.modules:
        import paraview.simple as simple
        check(not hasattr(simple, "ODTMesher"), "no plugin loaded (paraview.simple has no ODTMesher proxy)")

    mesher = odtmesh.vtkODTMesher()
    mesher.SetBoundaryIdArray("None")
    mesher.SetNumberOfInteriorPoints(150)
    mesher.SetOptimizerToLBFGS()
    mesher.SetMaxIterations(5)
    check(mesher.GetNumberOfInteriorPoints() == 150 and mesher.GetBoundaryIdArray() == "None"
          and mesher.GetOptimizer() == odtmesh.vtkODTMesher.LBFGS, "the wrapped setters and getters work")
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(args.data, "cube_coarse.vtp"))
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetRemeshBoundary(True)
    mesher.SetNumberOfSurfacePoints(300)
    mesher.Update()
    mesh = mesher.GetOutput()
    boundary = mesher.GetOutputDataObject(2)
    history = mesher.GetOutputDataObject(1)
    check(mesh.GetNumberOfCells() > 0 and boundary.GetNumberOfCells() > 0 and history.GetNumberOfRows() > 0,
          "vtkODTMesher: mesh, history and boundary outputs", "%d tets, %d rows, %d triangles" % (
              mesh.GetNumberOfCells(), history.GetNumberOfRows(), boundary.GetNumberOfCells()))
    ids = boundary.GetCellData().GetArray("BoundaryId")
    tags = sorted({int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())}) if ids else []
    check(tags == [1, 2, 3, 4, 5, 6], "the remeshed cube's Boundary has the six patches 1..6", str(tags))

    # Two volume groups: what vtkODTMeshWriter does with a RegionId array.
    regions = vtkIntArray()
    regions.SetName("RegionId")
    counts = {1: 0, 2: 0}
    for c in range(mesh.GetNumberOfCells()):
        cell = mesh.GetCell(c)
        x = sum(mesh.GetPoint(cell.GetPointId(k))[0] for k in range(4)) / 4.0
        r = 1 if x < 0 else 2
        counts[r] += 1
        regions.InsertNextValue(r)
    mesh.GetCellData().AddArray(regions)
    writer = odtmesh.vtkODTMeshWriter()
    writer.SetInputData(mesh)
    writer.SetInputData(1, boundary)
    out = os.path.join(tmp, "regions.msh")
    writer.SetFileName(out)
    check(writer.Write() == 1 and os.path.isfile(out), "vtkODTMeshWriter writes %s" % os.path.basename(out),
          writer.GetLastError())
    try:
        import meshio
    except ImportError:
        meshio = None
        print("SKIP: no meshio in this Python (%s): the .msh is checked in text" % sys.executable)
    if meshio:
        m = meshio.read(out)
        groups = {}
        for block, phys in zip(m.cells, m.cell_data["gmsh:physical"]):
            if block.type == "tetra":
                for p in phys:
                    groups[int(p)] = groups.get(int(p), 0) + 1
        check(groups == counts, "meshio reads two volume groups with their tets", "%s vs %s" % (groups, counts))
    else:
        text = open(out).read()
        check('3 1 "Region1"' in text and '3 2 "Region2"' in text, "the .msh names Region1 and Region2")

    bad = odtmesh.vtkODTMeshWriter()
    bad.SetInputData(mesh)
    bad.SetFileName(os.path.join(tmp, "mesh.stl"))
    bad.GlobalWarningDisplayOff()
    ok = bad.Write()
    check(ok == 0 and "unknown mesh format '.stl'" in bad.GetLastError()
          and not os.path.exists(os.path.join(tmp, "mesh.stl")),
          "vtkODTMeshWriter refuses .stl with a clear error, writes nothing", bad.GetLastError())
    return summary()


if __name__ == "__main__":
    sys.exit(main())

// SPDX-License-Identifier: BSD-3-Clause
// consumer SURFACE.stl OUT.msh: vtkSTLReader -> vtkODTMesher -> vtkODTMeshWriter.
#include <vtkNew.h>
#include <vtkODTMeshWriter.h>
#include <vtkODTMesher.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkUnstructuredGrid.h>

#include <cstdio>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: consumer SURFACE.stl OUT\n");
    return 2;
  }
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetNumberOfInteriorPoints(200);
  mesher->SetOptimizerToLBFGS();
  mesher->SetMaxIterations(5);
  vtkNew<vtkODTMeshWriter> writer;
  writer->SetInputConnection(mesher->GetOutputPort(0));
  writer->SetBoundaryConnection(mesher->GetOutputPort(2));
  writer->SetFileName(argv[2]);
  if (!writer->Write())
  {
    std::fprintf(stderr, "consumer: %s\n", writer->GetLastError());
    return 1;
  }
  std::printf("tetrahedra %lld\n", static_cast<long long>(mesher->GetOutput()->GetNumberOfCells()));
  return 0;
}

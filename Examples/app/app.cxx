// app [SURFACE.stl [OUT.msh]]: meshes a CAD part (Data/bracket.stl) into a
// Gmsh file whose boundary triangles carry their tags.
#include <vtkNew.h>
#include <vtkODTMeshWriter.h>
#include <vtkODTMesher.h>
#include <vtkSTLReader.h>
#include <vtkUnstructuredGrid.h>

#include <iostream>

int main(int argc, char* argv[])
{
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(argc > 1 ? argv[1] : "Data/bracket.stl");
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetNumberOfInteriorPoints(5000);
  mesher->SetOptimizerToLBFGS();
  vtkNew<vtkODTMeshWriter> writer; // format from the extension
  writer->SetInputConnection(mesher->GetOutputPort(0));
  writer->SetBoundaryConnection(mesher->GetOutputPort(2));
  writer->SetFileName(argc > 2 ? argv[2] : "part.msh");
  if (!writer->Write())
  {
    std::cerr << writer->GetLastError() << "\n";
    return 1;
  }
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  std::cout << mesh->GetNumberOfPoints() << " vertices, " << mesh->GetNumberOfCells() << " tetrahedra\n";
  return 0;
}

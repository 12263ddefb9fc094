// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMesher on every surface of Data/ (uniform and graded), with its
// defaults' sliver perturbation and quality improvement: the output is a
// valid tetrahedral mesh of exactly the enclosed volume, bounded by exactly
// the input triangles, and carries the documented arrays.
#include "odtVTKTestUtilities.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkODTMesher.h"
#include "vtkXMLImageDataReader.h"

using odttest::Check;

namespace
{

void MeshAndCheck(const std::string& dataDir, const std::string& surfaceName, const std::string& densityName,
  int points)
{
  std::printf("--- %s%s%s, %d interior points\n", surfaceName.c_str(), densityName.empty() ? "" : " with ",
    densityName.c_str(), points);
  vtkSmartPointer<vtkPolyData> surface = odttest::ReadSurface(dataDir + "/" + surfaceName);
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  vtkNew<vtkXMLImageDataReader> densityReader;
  if (!densityName.empty())
  {
    densityReader->SetFileName((dataDir + "/" + densityName).c_str());
    mesher->SetInputConnection(1, densityReader->GetOutputPort());
    mesher->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Density");
  }
  mesher->SetNumberOfInteriorPoints(points);
  mesher->SetOptimizerToLBFGS(); // GlobalODT is covered by TestODTMesherGlobal
  mesher->SetMaxIterations(100);
  mesher->SetRandomSeed(3);
  vtkNew<odttest::MessageCatcher> catcher;
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->AddObserver(vtkCommand::WarningEvent, catcher);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  Check(catcher->Errors.empty(), "no error (" + catcher->Errors + ")");
  Check(catcher->Warnings.empty(), "no warning (" + catcher->Warnings + ")");
  const odttest::MeshCheck c = odttest::CheckMesh(mesh, surface);
  const double enclosed = odttest::EnclosedVolume(surface);
  std::printf("%lld points, %lld tets, volume %.12f (surface encloses %.12f)\n",
    static_cast<long long>(mesh->GetNumberOfPoints()), static_cast<long long>(mesh->GetNumberOfCells()), c.volume,
    enclosed);
  Check(mesh->GetNumberOfCells() > 0 && c.nonTetra == 0, "the output is made of tetrahedra only");
  Check(c.nonPositive == 0, "every tet has positive volume");
  Check(c.boundaryIsInput, "the boundary faces of the output are exactly the input triangles");
  Check(std::abs(c.volume - enclosed) <= 1e-9 * enclosed, "the tet volumes add up to the enclosed volume (rel. 1e-9)");
  Check(c.movedInputVertices == 0, "every input vertex is in the output, first and unmoved");
  const auto field = [&](const char* name) {
    vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
    return a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0) : std::nan("");
  };
  Check(mesh->GetNumberOfPoints() ==
      surface->GetNumberOfPoints() + points + field("SteinerPoints") + field("InsertedPoints") - field("RemovedPoints"),
    "the output has the input vertices plus the requested interior points (plus Steiner points, plus the "
    "improvement's inserted points, minus its removed ones)");
  std::printf("improvement: %g operations, %g tets outside [30°, 135°], Delaunay %g\n", field("ImprovementOperations"),
    field("TetsOutsideDihedralTargets"), field("Delaunay"));
  Check(field("Delaunay") == 0.0 || field("Delaunay") == 1.0, "field data Delaunay is 0 or 1");
  for (const char* name : { "RadiusRatio", "MinDihedralAngle", "MaxDihedralAngle", "Volume" })
  {
    vtkDataArray* a = mesh->GetCellData()->GetArray(name);
    Check(a && a->GetNumberOfTuples() == mesh->GetNumberOfCells(), std::string("cell array ") + name);
  }
  for (const char* name : { "Density", "BoundaryPoint" })
  {
    vtkDataArray* a = mesh->GetPointData()->GetArray(name);
    Check(a && a->GetNumberOfTuples() == mesh->GetNumberOfPoints(), std::string("point array ") + name);
  }
  vtkDataArray* boundary = mesh->GetPointData()->GetArray("BoundaryPoint");
  vtkIdType flagged = 0;
  for (vtkIdType i = 0; boundary && i < boundary->GetNumberOfTuples(); ++i)
  {
    flagged += boundary->GetTuple1(i) == 1 && i < surface->GetNumberOfPoints();
  }
  Check(flagged == surface->GetNumberOfPoints(), "BoundaryPoint is 1 exactly on the input vertices");
  // The dihedral arrays against an independent computation, on every tet.
  Check(odttest::CheckDihedralArrays(mesh).error < 1e-6,
    "MinDihedralAngle and MaxDihedralAngle are the extremes of the six dihedral angles (1e-6 degrees)");
  vtkDataArray* rr = mesh->GetCellData()->GetArray("RadiusRatio");
  vtkDataArray* vol = mesh->GetCellData()->GetArray("Volume");
  double rrMin = 1.0, rrMean = 0.0, volSum = 0.0;
  for (vtkIdType i = 0; rr && vol && i < rr->GetNumberOfTuples(); ++i)
  {
    rrMin = std::min(rrMin, rr->GetTuple1(i));
    rrMean += rr->GetTuple1(i) / rr->GetNumberOfTuples();
    volSum += vol->GetTuple1(i);
  }
  std::printf("radius ratio mean %.4f min %.4f\n", rrMean, rrMin);
  Check(rrMin > 0.0 && rrMean > 0.75, "RadiusRatio in (0, 1], mean above 0.75 after optimisation");
  Check(std::abs(volSum - enclosed) <= 1e-9 * enclosed, "the Volume array adds up to the enclosed volume");
  vtkDataArray* energy = mesh->GetFieldData()->GetArray("ODTEnergy");
  Check(energy && energy->GetTuple1(0) > 0.0, "field data ODTEnergy is positive");
  Check(mesh->GetFieldData()->GetArray("Iterations") != nullptr, "field data Iterations");
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  const std::string data = argv[1];
  MeshAndCheck(data, "cube_coarse.vtp", "", 300);
  MeshAndCheck(data, "cube.vtp", "", 3000);
  MeshAndCheck(data, "sphere.vtp", "", 800);
  MeshAndCheck(data, "sphere.vtp", "sphere_r2_density.vti", 800);
  MeshAndCheck(data, "lshape.vtp", "", 800);
  MeshAndCheck(data, "torus.vtp", "", 600);
  MeshAndCheck(data, "cube_coarse.vtp", "cube_fig8_density.vti", 600);
  return odttest::Failures() == 0 ? 0 : 1;
}
